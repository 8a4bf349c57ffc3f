// libFuzzer's entry point for one target, chosen at compile time
// (COAGULUM_FUZZ_TARGET, a function of fuzz.hpp).
#include "tests/fuzz/fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return coagulum::fuzz::COAGULUM_FUZZ_TARGET(data, size);
}
