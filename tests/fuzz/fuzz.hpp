#pragma once
// The fuzz targets. Each takes one input and returns 0; a clean rejection
// (coagulum::Error) is an answer like any other. Anything else that escapes (an
// exception of another type, a crash, a leak, a hang, a sanitizer report) is a
// finding. The same functions back the libFuzzer executables (libfuzzer.cpp)
// and the corpus replay of the test suite (replay.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

namespace coagulum::fuzz {

int scenario(const std::uint8_t* data, std::size_t size);
int set(const std::uint8_t* data, std::size_t size);
int sweep(const std::uint8_t* data, std::size_t size);
int trajectory(const std::uint8_t* data, std::size_t size);
int checkpoint(const std::uint8_t* data, std::size_t size);

// A directory of this process's own, removed at exit.
const std::string& work_dir();
// Writes the bytes to work_dir()/name; returns the path.
std::string write_file(const std::string& name, const std::uint8_t* data, std::size_t size);

// Whether YAML text names `plugins` anywhere, raw or in any decoded scalar (a
// key written "\x70lugins" included). Such inputs are skipped: a scenario's
// `plugins:` are libraries that the loader opens.
bool names_plugins(const std::string& text);

}  // namespace coagulum::fuzz
