// The `force-curve` and `barrier` commands of the built program, run on
// scenarios/two_particles.yaml, against the mpmath reference tables.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/reference/reference_csv.hpp"
#include "tests/support.hpp"

namespace ref = coagulum::test::reference;

namespace {

struct Output {
  int status = -1;
  std::string text;
};

// Runs the program with `args` and returns its standard output.
Output run_program(const std::string& args) {
  const std::string cmd = std::string("'") + COAGULUM_EXE + "' -q " + args + " 2>/dev/null";
  Output out;
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 4096> buf{};
  std::size_t got;
  while ((got = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.text.append(buf.data(), got);
  const int st = pclose(pipe);
  out.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

// The scenario's path, quoted for the shell.
std::string scenario() {
  std::string s(1, '\'');
  s += coagulum::test::source_path("scenarios/two_particles.yaml");
  s += '\'';
  return s;
}

struct Row {
  double h, U, F;
};

// The tab-separated `h U F` table after its header line.
std::vector<Row> parse_table(const std::string& text) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (!header) {
      header = line == "h\tU\tF";
      continue;
    }
    Row r{};
    char* p = line.data();
    char* end = nullptr;
    r.h = std::strtod(p, &end);
    REQUIRE(end != p);
    p = end;
    r.U = std::strtod(p, &end);
    REQUIRE(end != p);
    p = end;
    r.F = std::strtod(p, &end);
    REQUIRE(end != p);
    rows.push_back(r);
  }
  CHECK(header);
  return rows;
}

// The acceptance criterion: every row within 1e-9 relative of the reference.
// scripts/reference_values checks that no grid point lies where U or F is a
// near-cancellation (condition number below 1e5), so a purely relative
// comparison is meaningful at every row.
constexpr double cli_rtol = 1e-9;

void check_curve(const std::string& table, const std::string& h_min, const std::string& h_max,
                 int n) {
  const Output out = run_program("force-curve " + scenario() + " --h-min " + h_min + " --h-max " +
                                 h_max + " --n " + std::to_string(n));
  REQUIRE(out.status == 0);
  const std::vector<Row> got = parse_table(out.text);
  const ref::Table want(table);
  REQUIRE(got.size() == static_cast<std::size_t>(n));
  REQUIRE(want.size() == got.size());
  int bad = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const double h = want.num(k, "h");
    CAPTURE(k);
    CAPTURE(h);
    // The program and the script form the grid with the same double arithmetic,
    // and both print h so that it reads back exactly.
    CHECK(got[k].h == h);
    CAPTURE(ref::rel_diff(got[k].U, want.num(k, "U")));
    CAPTURE(ref::rel_diff(got[k].F, want.num(k, "F")));
    const bool ok = ref::near(got[k].U, want.num(k, "U"), cli_rtol) &&
                    ref::near(got[k].F, want.num(k, "F"), cli_rtol);
    CHECK(ok);
    bad += !ok;
  }
  CHECK(bad == 0);
}

std::map<std::string, std::string> parse_report(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) kv[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return kv;
}

double number(const std::map<std::string, std::string>& kv, const std::string& key) {
  auto it = kv.find(key);
  REQUIRE_MESSAGE(it != kv.end(), "barrier output has no key " << key);
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  REQUIRE_MESSAGE(end != it->second.c_str(), key << ": not a number: " << it->second);
  return v;
}

}  // namespace

TEST_CASE(
    "force-curve near contact (-3.5 nm to 12.5 nm - 161 rows) matches the reference to 1e-9") {
  check_curve("force_curve_contact.csv", "-3.5e-09", "1.25e-08", 161);
}

TEST_CASE(
    "force-curve to the vdw cutoff (-3 nm to 197 nm - 101 rows) matches the reference to 1e-9") {
  check_curve("force_curve_wide.csv", "-3e-09", "1.97e-07", 101);
}

TEST_CASE("barrier reports U_max - h_x - F_C - a0 and the primary minimum of the reference") {
  const Output out = run_program("barrier " + scenario());
  REQUIRE(out.status == 0);
  const auto kv = parse_report(out.text);
  // The report prints 10 significant digits: a rounding of at most 5e-10
  // relative, on values the program computes to ~1e-12.
  const double tol = 1e-9;
  CHECK(ref::near(number(kv, "U_max_J"), ref::constant("U_max"), tol));
  CHECK(ref::near(number(kv, "U_max_kT"), ref::constant("U_max_kT"), tol));
  CHECK(ref::near(number(kv, "h_at_U_max"), ref::constant("h_at_U_max"), tol));
  CHECK(ref::near(number(kv, "U_max_unshifted_kT"),
                  ref::constant("U_max_unshifted") / ref::constant("kT"), tol));
  CHECK(ref::near(number(kv, "h_x"), ref::constant("h_x"), tol));
  CHECK(ref::near(number(kv, "F_C"), ref::constant("F_C"), tol));
  CHECK(ref::near(number(kv, "a0"), ref::constant("a0"), tol));
  CHECK(ref::near(number(kv, "delta_c"), ref::constant("delta_c"), tol));
  CHECK(ref::near(number(kv, "h_primary_min"), ref::constant("h_primary_min"), tol));
  CHECK(ref::near(number(kv, "U_primary_min_J"), ref::constant("U_primary_min"), tol));
  CHECK(ref::near(number(kv, "kT_J"), ref::constant("kT"), tol));
  // eq 1 with alpha = 1.
  CHECK(ref::near(number(kv, "Pe_c_theory"), ref::constant("U_max_kT") / 2, tol));
  // MODEL.md's numbers, to the digits it quotes.
  CHECK(std::fabs(number(kv, "U_max_kT") - 17.5) <= 0.05);
  CHECK(std::fabs(number(kv, "h_x") - 0.250e-9) <= 0.0005e-9);
  CHECK(std::fabs(number(kv, "F_C") - 7.07e-10) <= 0.005e-10);
  CHECK(std::fabs(number(kv, "a0") - 13.65e-9) <= 0.005e-9);
  CHECK(std::fabs(number(kv, "h_primary_min") - (-3.22e-9)) <= 0.005e-9);
}
