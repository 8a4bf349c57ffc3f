#pragma once
// Reader for the reference tables in tests/reference/*.csv, which
// scripts/reference_values computes with mpmath from the formulas of MODEL.md
// (independently of the C++ under test). Lines starting with '#' are comments;
// the first other line names the columns.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/engine/profile.hpp"
#include "tests/support.hpp"

namespace coagulum::test::reference {

class Table {
 public:
  explicit Table(const std::string& name) : name_(name) {
    const std::string path = source_path("tests/reference/" + name);
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open reference table " + path);
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> cells = split(line);
      if (header) {
        for (std::size_t k = 0; k < cells.size(); ++k) index_[cells[k]] = k;
        header = false;
      } else {
        if (cells.size() != index_.size())
          throw std::runtime_error(name + ": a row with the wrong number of cells: " + line);
        rows_.push_back(std::move(cells));
      }
    }
    if (rows_.empty()) throw std::runtime_error(name + ": no rows");
  }

  std::size_t size() const { return rows_.size(); }
  const std::string& text(std::size_t row, const std::string& col) const {
    return rows_.at(row).at(column(col));
  }
  double num(std::size_t row, const std::string& col) const {
    const std::string& s = text(row, col);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0')
      throw std::runtime_error(name_ + ": not a number: '" + s + "' in column " + col);
    return v;
  }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  }
  std::size_t column(const std::string& col) const {
    auto it = index_.find(col);
    if (it == index_.end()) throw std::runtime_error(name_ + ": no column " + col);
    return it->second;
  }

  std::string name_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> rows_;
};

// constants.csv as a key -> value map.
inline double constant(const std::string& key) {
  static const std::map<std::string, double> values = [] {
    const Table t("constants.csv");
    std::map<std::string, double> m;
    for (std::size_t r = 0; r < t.size(); ++r) m[t.text(r, "key")] = t.num(r, "value");
    return m;
  }();
  auto it = values.find(key);
  if (it == values.end()) throw std::runtime_error("constants.csv: no key " + key);
  return it->second;
}

// |got - want| <= rtol |want| + atol. atol is a round-off floor: a few ulps of
// the magnitudes the value is computed from (0 for a purely relative check).
inline bool near(double got, double want, double rtol, double atol = 0) {
  return std::fabs(got - want) <= rtol * std::fabs(want) + atol;
}

// The relative difference, for messages.
inline double rel_diff(double got, double want) {
  return want == 0 ? std::fabs(got) : std::fabs(got - want) / std::fabs(want);
}

// A force-shifted term of a profile against the reference's U_shifted and
// F_shifted columns of terms.csv, below its cutoff, and exactly zero at and beyond
// it. U_s = U - U_c + (h - h_c) F_c cancels to ~(h - h_c)^2 near the cutoff, so
// its error is that of its parts: the raw U carries up to raw_rtol of itself,
// the raw F a few ulps. Floors: raw_rtol of the energy parts, 1e-14 (45 ulps) of
// the force parts. Returns the number of rows below the cutoff.
inline int check_shift_against_reference(const NormalProfile& p, const std::string& term,
                                         double h_cut, double raw_rtol) {
  const Table t("terms.csv");
  double U_c = 0, F_c = 0;
  bool found = false;
  for (std::size_t r = 0; r < t.size(); ++r)
    if (t.text(r, "term") == term && t.num(r, "h") == h_cut) {
      U_c = t.num(r, "U");
      F_c = t.num(r, "F");
      found = true;
    }
  REQUIRE(found);
  int n = 0;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t.text(r, "term") != term) continue;
    const double h = t.num(r, "h");
    CAPTURE(h);
    if (h >= h_cut) {
      CHECK(p.noncontact_energy(h) == 0.0);
      CHECK(p.noncontact_force(h) == 0.0);
      continue;
    }
    const double sU = std::fabs(t.num(r, "U")) + std::fabs(U_c) + std::fabs((h - h_cut) * F_c);
    const double sF = std::fabs(t.num(r, "F")) + std::fabs(F_c);
    CHECK(near(p.noncontact_energy(h), t.num(r, "U_shifted"), raw_rtol, raw_rtol * sU));
    CHECK(near(p.noncontact_force(h), t.num(r, "F_shifted"), raw_rtol, 1e-14 * sF));
    ++n;
  }
  return n;
}

}  // namespace coagulum::test::reference
