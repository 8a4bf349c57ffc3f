#pragma once
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace coagulum {

// One declared parameter of a plug-in or a scenario section.
struct ParamSpec {
  std::string name;
  std::string unit;                     // SI unit, "-" for dimensionless
  std::string doc;                      // one line
  std::optional<double> default_value;  // empty: required
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  bool integer = false;
  bool optional = false;  // no default, may be left out

  bool required() const { return !default_value.has_value() && !optional; }
  bool in_range(double v) const;
  std::string range_text() const;  // e.g. "(0, inf)"
};

// A declared schema: the parameters a section accepts.
struct Schema {
  std::vector<ParamSpec> params;
  // Keys that hold a string rather than a number (e.g. "kind"), with allowed values
  // (empty: any string).
  std::map<std::string, std::vector<std::string>> strings;

  const ParamSpec* find(const std::string& name) const;
};

// Builders so that a schema reads like a table.
ParamSpec positive(std::string name, std::string unit, std::optional<double> def, std::string doc);
ParamSpec non_negative(std::string name, std::string unit, std::optional<double> def,
                       std::string doc);
ParamSpec optional_ranged(std::string name, std::string unit, double min, double max,
                          std::string doc);
ParamSpec ranged(std::string name, std::string unit, std::optional<double> def, double min,
                 double max, std::string doc);

// Validated values of a section (numbers by name, strings by name).
class Params {
 public:
  double operator[](const std::string& name) const;
  double get(const std::string& name, double fallback) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  void set(const std::string& name, double v) { values_[name] = v; }
  const std::string& str(const std::string& name) const;
  void set_str(const std::string& name, std::string v) { strings_[name] = std::move(v); }
  bool has_str(const std::string& name) const { return strings_.count(name) != 0; }
  const std::map<std::string, double>& values() const { return values_; }
  const std::map<std::string, std::string>& strings() const { return strings_; }

  // All defaults of a schema (tests and tools build plug-ins from these).
  static Params defaults(const Schema& schema);

 private:
  std::map<std::string, double> values_;
  std::map<std::string, std::string> strings_;
};

}  // namespace coagulum
