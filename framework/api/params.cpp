#include "framework/api/params.hpp"

#include <fmt/format.h>

#include <cmath>

#include "framework/api/error.hpp"

namespace coagulum {

bool ParamSpec::in_range(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_exclusive ? v <= min : v < min) return false;
  if (max_exclusive ? v >= max : v > max) return false;
  if (integer && v != std::floor(v)) return false;
  return true;
}

std::string ParamSpec::range_text() const {
  auto num = [](double x) {
    return std::isinf(x) ? std::string(x < 0 ? "-inf" : "inf") : fmt::format("{:g}", x);
  };
  return fmt::format("{}{}, {}{}", min_exclusive || std::isinf(min) ? "(" : "[", num(min), num(max),
                     max_exclusive || std::isinf(max) ? ")" : "]");
}

const ParamSpec* Schema::find(const std::string& name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

ParamSpec positive(std::string name, std::string unit, std::optional<double> def, std::string doc) {
  ParamSpec p{std::move(name), std::move(unit), std::move(doc), def};
  p.min = 0.0;
  p.min_exclusive = true;
  return p;
}

ParamSpec non_negative(std::string name, std::string unit, std::optional<double> def,
                       std::string doc) {
  ParamSpec p{std::move(name), std::move(unit), std::move(doc), def};
  p.min = 0.0;
  return p;
}

ParamSpec ranged(std::string name, std::string unit, std::optional<double> def, double min,
                 double max, std::string doc) {
  ParamSpec p{std::move(name), std::move(unit), std::move(doc), def};
  p.min = min;
  p.max = max;
  return p;
}

ParamSpec optional_ranged(std::string name, std::string unit, double min, double max,
                          std::string doc) {
  ParamSpec p = ranged(std::move(name), std::move(unit), std::nullopt, min, max, std::move(doc));
  p.optional = true;
  return p;
}

double Params::operator[](const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error(fmt::format("internal: parameter '{}' was not set", name));
  return it->second;
}

double Params::get(const std::string& name, double fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

const std::string& Params::str(const std::string& name) const {
  auto it = strings_.find(name);
  if (it == strings_.end()) throw Error(fmt::format("internal: string '{}' was not set", name));
  return it->second;
}

Params Params::defaults(const Schema& schema) {
  Params p;
  for (const auto& s : schema.params)
    if (s.default_value) p.set(s.name, *s.default_value);
  return p;
}

}  // namespace coagulum
