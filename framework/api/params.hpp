#pragma once
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace coagulum {

// One declared numeric parameter of a plug-in or a scenario section. The
// schema is the only place that says what a key defaults to: validation fills
// the default in, and the code that reads the parameters takes them as given.
struct ParamSpec {
  std::string name;
  std::string unit;                     // SI unit, "-" for dimensionless
  std::string doc;                      // one line
  std::optional<double> default_value;  // empty: required, unless optional
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  bool integer = false;
  bool optional = false;  // no default, may be left out (read it after Params::has)
  // A key of the same schema that may be given in this one's place
  // (normal_dissipation's restitution for alpha_f): giving both is an error,
  // and this key's default applies only when neither is given. Such a default
  // is not written into the resolved scenario, which so still takes either.
  std::string alternative;

  bool required() const { return !default_value.has_value() && !optional; }
  bool in_range(double v) const;
  std::string range_text() const;  // e.g. "(0, inf)"
};

// One declared key that holds a name rather than a number (an integrator's
// method, say).
struct StringSpec {
  std::string name;
  std::vector<std::string> allowed;          // empty: any name
  std::optional<std::string> default_value;  // empty: required, unless optional
  std::string doc;                           // one line
  bool optional = false;                     // no default, may be left out

  bool required() const { return !default_value.has_value() && !optional; }
};

// A declared schema: the keys a section accepts.
struct Schema {
  std::vector<ParamSpec> params;
  std::vector<StringSpec> strings;

  const ParamSpec* find(const std::string& name) const;
  const StringSpec* find_string(const std::string& name) const;
  // What makes the schema inconsistent (a key declared twice, optional with a
  // default, an alternative that names no numeric key of it, a default outside
  // the range or the allowed names); empty when nothing does.
  std::string problem() const;
};

// Builders so that a schema reads like a table.
ParamSpec positive(std::string name, std::string unit, std::optional<double> def, std::string doc);
ParamSpec non_negative(std::string name, std::string unit, std::optional<double> def,
                       std::string doc);
ParamSpec optional_ranged(std::string name, std::string unit, double min, double max,
                          std::string doc);
ParamSpec ranged(std::string name, std::string unit, std::optional<double> def, double min,
                 double max, std::string doc);

// Validated values of a section (numbers by name, strings by name), with the
// schema's defaults filled in: a key with a default is always there.
class Params {
 public:
  double operator[](const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  void set(const std::string& name, double v) { values_[name] = v; }
  const std::string& str(const std::string& name) const;
  void set_str(const std::string& name, std::string v) { strings_[name] = std::move(v); }
  bool has_str(const std::string& name) const { return strings_.count(name) != 0; }
  const std::map<std::string, double>& values() const { return values_; }
  const std::map<std::string, std::string>& strings() const { return strings_; }

  // All defaults of a schema, numbers and names (tests and tools build
  // plug-ins from these).
  static Params defaults(const Schema& schema);

 private:
  std::map<std::string, double> values_;
  std::map<std::string, std::string> strings_;
};

}  // namespace coagulum
