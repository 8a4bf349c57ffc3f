#pragma once
// Runs the program as a user would, from the source tree, and collects what it
// printed.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace coagulum::test {

struct Cli {
  int status = -1;  // exit status; -1 when the program did not exit normally
  std::string out;  // stdout and stderr
};

// A shell command run from the source tree, its output collected.
inline Cli shell(const std::string& command) {
  const std::string cmd = fmt::format("cd '{}' && {} 2>&1", COAGULUM_SOURCE_DIR, command);
  Cli r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int st = pclose(p);
  if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
  return r;
}

inline Cli cli(const std::string& args) {
  return shell(fmt::format("'{}' {}", COAGULUM_EXE, args));
}

}  // namespace coagulum::test
