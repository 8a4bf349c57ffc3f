#pragma once
// The summary of a run or an analysis: scalar results with their units, written
// as DIR/summary.yaml and printed on the terminal.
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace coagulum {

// One scalar result: `key: {value: ..., unit: ...}` in summary.yaml, with an
// optional note (why a value is missing, what it means).
struct SummaryEntry {
  using Value = std::variant<std::monostate, bool, std::int64_t, double, std::string>;
  std::string key;
  Value value;  // monostate: null
  std::string unit;
  std::string note;
};
using Summary = std::vector<SummaryEntry>;

const SummaryEntry* find_entry(const Summary& s, const std::string& key);
std::string summary_yaml(const Summary& s);
// One `key: value unit` line per entry, for the terminal.
std::string summary_text(const Summary& s);

// Builds a Summary entry by entry; a double that is not finite is stored as
// null with a note saying so.
class SummaryBuilder {
 public:
  void add(std::string key, SummaryEntry::Value v, std::string unit, std::string note = {});
  void count(std::string key, std::uint64_t n, std::string note = {}) {
    add(std::move(key), static_cast<std::int64_t>(n), "-", std::move(note));
  }
  Summary take() { return std::move(s_); }

 private:
  Summary s_;
};

}  // namespace coagulum
