// The scenario loader on arbitrary text.
#include "framework/config/scenario.hpp"

#include "framework/api/error.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace coagulum::fuzz {

int scenario(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (names_plugins(text)) return 0;
  try {
    (void)parse_scenario(text, "<fuzz>");
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace coagulum::fuzz
