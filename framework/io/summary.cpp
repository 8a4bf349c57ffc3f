// The summary record (framework/io/summary.hpp): lookup, its YAML and its
// terminal text.
#include "framework/io/summary.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <type_traits>
#include <utility>

namespace coagulum {

const SummaryEntry* find_entry(const Summary& s, const std::string& key) {
  for (const auto& e : s)
    if (e.key == key) return &e;
  return nullptr;
}

namespace {

void emit_value(YAML::Emitter& out, const SummaryEntry::Value& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          out << YAML::Null;
        else
          out << x;
      },
      v);
}

std::string value_text(const SummaryEntry::Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::monostate>)
          return "null";
        else if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, double>)
          return fmt::format("{:.6g}", x);
        else if constexpr (std::is_same_v<T, std::string>)
          return x;
        else
          return fmt::format("{}", x);
      },
      v);
}

}  // namespace

std::string summary_yaml(const Summary& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  for (const auto& e : s) {
    out << YAML::Key << e.key << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "value" << YAML::Value;
    emit_value(out, e.value);
    out << YAML::Key << "unit" << YAML::Value << e.unit;
    if (!e.note.empty()) out << YAML::Key << "note" << YAML::Value << e.note;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string summary_text(const Summary& s) {
  std::string t;
  for (const auto& e : s) {
    t += fmt::format("{}: {}", e.key, value_text(e.value));
    if (!e.unit.empty() && e.unit != "-") t += " " + e.unit;
    if (!e.note.empty()) t += fmt::format("  ({})", e.note);
    t += "\n";
  }
  return t;
}

void SummaryBuilder::add(std::string key, SummaryEntry::Value v, std::string unit,
                         std::string note) {
  if (const double* d = std::get_if<double>(&v); d && !std::isfinite(*d)) {
    note =
        std::string(std::isnan(*d) ? "undefined" : "infinite") + (note.empty() ? "" : "; " + note);
    v = std::monostate{};
  }
  s_.push_back({std::move(key), std::move(v), std::move(unit), std::move(note)});
}

}  // namespace coagulum
