// The checkpoint reader on a file of arbitrary bytes.
#include "framework/api/error.hpp"
#include "framework/io/h5md.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace coagulum::fuzz {

int checkpoint(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_file("checkpoint.h5", data, size);
  try {
    (void)read_checkpoint(path);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace coagulum::fuzz
