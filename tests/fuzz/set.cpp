// `--set` on the built-in scenario: one override per line of the input.
#include <vector>

#include "framework/api/error.hpp"
#include "framework/config/scenario.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace coagulum::fuzz {

int set(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("plugins") != std::string::npos) return 0;
  std::vector<std::string> overrides;
  for (std::size_t at = 0; at <= text.size();) {
    const auto nl = std::min(text.find('\n', at), text.size());
    overrides.push_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  try {
    (void)parse_scenario(builtin_scenario_text(), "<builtin>", overrides);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace coagulum::fuzz
