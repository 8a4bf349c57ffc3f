#include "framework/api/params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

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

const StringSpec* Schema::find_string(const std::string& name) const {
  for (const auto& s : strings)
    if (s.name == name) return &s;
  return nullptr;
}

std::string Schema::problem() const {
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  for (const auto& s : strings) names.push_back(s.name);
  for (std::size_t k = 0; k < names.size(); ++k)
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(k), names[k]) !=
        names.begin() + static_cast<std::ptrdiff_t>(k))
      return fmt::format("key '{}' is declared twice", names[k]);
  for (const auto& p : params) {
    if (p.optional && p.default_value)
      return fmt::format("key '{}' is optional and has a default", p.name);
    if (p.default_value && !p.in_range(*p.default_value))
      return fmt::format("the default {:g} of key '{}' is outside {}", *p.default_value, p.name,
                         p.range_text());
    if (!p.alternative.empty()) {
      const ParamSpec* a = find(p.alternative);
      if (!a || a == &p)
        return fmt::format("key '{}' names '{}' as its alternative, which is no other number key",
                           p.name, p.alternative);
      if (a->required())
        return fmt::format("key '{}' has the required key '{}' as its alternative", p.name,
                           p.alternative);
    }
  }
  for (const auto& s : strings) {
    if (s.optional && s.default_value)
      return fmt::format("key '{}' is optional and has a default", s.name);
    if (s.default_value && !s.allowed.empty() &&
        std::find(s.allowed.begin(), s.allowed.end(), *s.default_value) == s.allowed.end())
      return fmt::format("the default '{}' of key '{}' is not one of its names", *s.default_value,
                         s.name);
  }
  return {};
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

const std::string& Params::str(const std::string& name) const {
  auto it = strings_.find(name);
  if (it == strings_.end()) throw Error(fmt::format("internal: string '{}' was not set", name));
  return it->second;
}

Params Params::defaults(const Schema& schema) {
  Params p;
  for (const auto& s : schema.params)
    if (s.default_value) p.set(s.name, *s.default_value);
  for (const auto& s : schema.strings)
    if (s.default_value) p.set_str(s.name, *s.default_value);
  return p;
}

}  // namespace coagulum
