// Every input of tests/fuzz/corpus/<target>/ through its fuzz target, with
// whatever compiler builds the tests: the regression inputs of past findings
// and the seeds are checked in every test run, without libFuzzer.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "framework/api/error.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/h5md.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace fs = std::filesystem;

namespace {

using Target = int (*)(const std::uint8_t*, std::size_t);

// Runs every file of the target's corpus; returns how many there were.
std::size_t replay(const std::string& name, Target target) {
  const fs::path dir = fs::path(COAGULUM_FUZZ_CORPUS) / name;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    INFO("input ", f.string());
    CHECK_NOTHROW(target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
  return files.size();
}

}  // namespace

TEST_CASE("fuzz corpus: scenario loader") {
  CHECK(replay("scenario", coagulum::fuzz::scenario) > 0);
}
TEST_CASE("fuzz corpus: --set overrides") { CHECK(replay("set", coagulum::fuzz::set) > 0); }
TEST_CASE("fuzz corpus: sweep loader") { CHECK(replay("sweep", coagulum::fuzz::sweep) > 0); }
TEST_CASE("fuzz corpus: trajectory reader") {
  CHECK(replay("trajectory", coagulum::fuzz::trajectory) > 0);
}
TEST_CASE("fuzz corpus: checkpoint reader") {
  CHECK(replay("checkpoint", coagulum::fuzz::checkpoint) > 0);
}

TEST_CASE("fuzz harness: inputs that name plug-in libraries are recognised") {
  using coagulum::fuzz::names_plugins;
  CHECK(names_plugins("plugins: [libx.so]"));
  CHECK(names_plugins("\"\\x70lugins\": [libx.so]"));
  CHECK(names_plugins("set: { \"plugin\\u0073\": [libx.so] }\n---\n[unclosed"));
  CHECK(names_plugins("a: &a [*a]\nb: \"\\x70lugins\"\n"));
  CHECK_FALSE(names_plugins("scenario: x\nseed: 3\n"));
}

// Findings of the fuzz targets (docs/fuzzing.md), each also in the corpus.

TEST_CASE("fuzz finding: a token that starts no document is a syntax error and not a hang") {
  for (const char* text : {"[],", "{}\n,", ",", "scenario: x\n]"}) {
    INFO("text: ", text);
    try {
      (void)coagulum::parse_scenario(text, "<text>");
      FAIL("accepted");
    } catch (const coagulum::Error& e) {
      CHECK(std::string(e.what()).find("<text>:") == 0);
      CHECK(std::string(e.what()).find("YAML syntax error") != std::string::npos);
    }
  }
}

TEST_CASE("fuzz finding: a trajectory series whose step is a scalar is rejected") {
  const std::string path = std::string(COAGULUM_FUZZ_CORPUS) + "/trajectory/finding_scalar_step.h5";
  try {
    const coagulum::TrajectoryReader r(path);
    FAIL("accepted");
  } catch (const coagulum::Error& e) {
    CHECK(std::string(e.what()) == path + ": n_p/step: expected a series");
  }
}
