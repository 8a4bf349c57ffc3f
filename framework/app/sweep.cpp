#include "framework/app/sweep.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "framework/api/error.hpp"
#include "framework/app/console.hpp"
#include "framework/app/run.hpp"
#include "framework/config/scenario.hpp"
#include "framework/io/summary.hpp"

namespace coagulum {

namespace fs = std::filesystem;

namespace {

const char* kRecordFile = "sweep-run.yaml";

// Every run is a simulation, and the plan, the records and results.csv (rewritten
// after every run) grow with the number of runs.
constexpr double kMaxRuns = 100000;
// The longest name of a directory entry on the usual file systems.
constexpr std::size_t kMaxNameBytes = 255;

// Why `name` cannot be one directory name, or nothing.
std::optional<std::string> bad_dir_name(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name == "." || name == "..") return fmt::format("'{}' names no directory of its own", name);
  if (name.size() > kMaxNameBytes)
    return fmt::format("{} bytes, more than the {} a directory name may have", name.size(),
                       kMaxNameBytes);
  for (const char c : name)
    if (c == '/' || std::iscntrl(static_cast<unsigned char>(c)))
      return fmt::format("'{}' holds a '/' or a control character", name);
  return std::nullopt;
}

// Whether p exists; an error other than its absence (no permission, a name
// too long) is an Error naming it.
bool present(const fs::path& p) {
  std::error_code ec;
  const bool there = fs::exists(p, ec);
  if (ec) throw Error(fmt::format("{}: cannot access: {}", p.string(), ec.message()));
  return there;
}

std::string node_type(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return fmt::format("'{}'", n.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined node";
  }
}

// A number in its shortest exact form (6e5 -> 600000), anything else as written.
std::string normalized(const std::string& text) {
  if (text.empty()) return text;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end && *end == '\0' && std::isfinite(x)) return fmt::format("{}", x);
  return text;
}

std::string value_text(const YAML::Node& v) {
  if (v.IsScalar()) return v.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << v;
  return out.c_str();
}

class SweepValidator {
 public:
  explicit SweepValidator(std::string source) : source_(std::move(source)) {}
  void error(const YAML::Node& n, const std::string& path, const std::string& msg) {
    std::string where = source_;
    if (n.IsDefined() && !n.Mark().is_null())
      where = fmt::format("{}:{}:{}", source_, n.Mark().line + 1, n.Mark().column + 1);
    errors_.push_back(fmt::format("{}: {}: {}", where, path, msg));
  }
  const std::vector<std::string>& errors() const { return errors_; }

  // Every mapping of the tree: a key given twice is an error, as in a scenario.
  void unique_keys(const YAML::Node& n, const std::string& path) {
    if (n.IsSequence())
      for (std::size_t j = 0; j < n.size(); ++j) unique_keys(n[j], fmt::format("{}[{}]", path, j));
    if (!n.IsMap()) return;
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : n) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      const std::string kp = path.empty() ? k : path + "." + k;
      if (const auto [it, fresh] = seen.emplace(k, kv.first.Mark()); !fresh) {
        error(kv.first, kp,
              it->second.is_null() ? fmt::format("duplicate key '{}'", k)
                                   : fmt::format("duplicate key '{}' (first given at line {})", k,
                                                 it->second.line + 1));
        continue;
      }
      unique_keys(kv.second, kp);
    }
  }

  // A scenario key path: names joined by dots.
  bool key_path(const YAML::Node& k, const std::string& path) {
    if (!k.IsScalar()) {
      error(k, path, fmt::format("expected a key path such as domain.G, got {}", node_type(k)));
      return false;
    }
    const std::string s = k.Scalar();
    bool ok = !s.empty() && s.front() != '.' && s.back() != '.' && s.find("..") == s.npos &&
              s.find('=') == s.npos && s.find_first_of(" \t/") == s.npos;
    if (!ok) {
      error(k, path, fmt::format("'{}' is not a key path such as domain.G", s));
      return false;
    }
    if (s == "seed") {
      error(k, path, "the seed is not a point key: give `seeds:` (a count or a list)");
      return false;
    }
    return true;
  }

  // `set:` as a mapping key -> value or a list of "key=value".
  std::vector<std::pair<std::string, std::string>> sets(const YAML::Node& n,
                                                        const std::string& path) {
    std::vector<std::pair<std::string, std::string>> out;
    if (!n.IsDefined() || n.IsNull()) return out;
    if (n.IsMap()) {
      for (const auto& kv : n) {
        if (!key_path(kv.first, path)) continue;
        const std::string k = kv.first.Scalar();
        if (!kv.second.IsDefined() || kv.second.IsNull()) {
          error(kv.first, path + "." + k, "expected a value, got nothing");
          continue;
        }
        out.emplace_back(k, value_text(kv.second));
      }
    } else if (n.IsSequence()) {
      for (std::size_t j = 0; j < n.size(); ++j) {
        const YAML::Node e = n[j];
        const std::string p = fmt::format("{}[{}]", path, j);
        const auto eq = e.IsScalar() ? e.Scalar().find('=') : std::string::npos;
        if (eq == std::string::npos || eq == 0) {
          error(e, p, fmt::format("expected KEY.PATH=VALUE, got {}", node_type(e)));
          continue;
        }
        out.emplace_back(e.Scalar().substr(0, eq), e.Scalar().substr(eq + 1));
      }
    } else {
      error(n, path,
            fmt::format("expected a mapping of key paths to values (or a list of key=value), "
                        "got {}",
                        node_type(n)));
    }
    return out;
  }

 private:
  std::string source_;
  std::vector<std::string> errors_;
};

std::string sanitized(const std::string& s) {
  std::string r = s;
  for (char& c : r)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '=' ||
          c == '+' || c == '-'))
      c = '_';
  return r;
}

std::string last_component(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// The value at a dotted path of a YAML tree, as text; empty when absent.
std::string lookup(const YAML::Node& root, const std::string& path) {
  YAML::Node cur = YAML::Clone(root);
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (!cur.IsMap()) return {};
    YAML::Node next = cur[k];
    if (!next.IsDefined()) return {};
    cur = next;
  }
  if (cur.IsScalar()) return normalized(cur.Scalar());
  if (cur.IsNull()) return {};
  return value_text(cur);
}

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    out.close();
    if (!out) throw Error(fmt::format("{}: cannot write", tmp.string()));
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw Error(fmt::format("{}: cannot write: {}", path.string(), ec.message()));
}

std::string csv_field(const std::string& s) {
  // One line: a message's line breaks (and the indentation after them) become " | ".
  std::string t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\n') {
      t += s[i];
      continue;
    }
    t += " | ";
    while (i + 1 < s.size() && (s[i + 1] == ' ' || s[i + 1] == '\t')) ++i;
  }
  if (t.find_first_of(",\"") == std::string::npos) return t;
  std::string q = "\"";
  for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(const std::optional<double>& x) { return x ? fmt::format("{}", *x) : ""; }

std::size_t quantity(const char* name) {
  for (std::size_t q = 0; q < kSweepQuantities.size(); ++q)
    if (std::string(kSweepQuantities[q]) == name) return q;
  throw std::logic_error(name);
}

}  // namespace

// ---------------------------------------------------------------- the plan

std::vector<std::string> SweepPlan::sets(std::size_t i) const {
  std::vector<std::string> s = common;
  for (const auto& [k, v] : points.at(runs.at(i).point).overrides) s.push_back(k + "=" + v);
  s.push_back(fmt::format("seed={}", runs[i].seed));
  return s;
}

std::string SweepPlan::value(std::size_t i, std::size_t k) const {
  for (const auto& [key, v] : points.at(runs.at(i).point).overrides)
    if (key == keys.at(k)) return normalized(v);
  return base_values.at(k);
}

SweepPlan load_sweep(const std::string& path, const std::vector<std::string>& extra_sets) {
  return parse_sweep(read_input_file(path, "sweep"), path, extra_sets);
}

SweepPlan parse_sweep(const std::string& text, const std::string& source,
                      const std::vector<std::string>& extra_sets) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(fmt::format("{}:{}:{}: YAML syntax error: {}", source, e.mark.line + 1,
                            e.mark.column + 1, e.msg));
  }
  if (!root.IsMap())
    throw Error(fmt::format("{}: expected a mapping (sweep, scenario, set, seeds, points), got {}",
                            source, node_type(root)));
  SweepValidator v(source);
  v.unique_keys(root, "");
  SweepPlan plan;
  plan.source = source;
  const std::set<std::string> known = {"sweep", "scenario", "set", "seeds", "points"};
  for (const auto& kv : root) {
    const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (!known.count(k))
      v.error(
          kv.first, k,
          fmt::format("unknown key '{}'; expected one of: sweep, scenario, set, seeds, points", k));
  }

  plan.name = fs::path(source).stem().string();
  if (const YAML::Node n = root["sweep"]; n.IsDefined()) {
    if (!n.IsScalar() || n.Scalar().empty() || sanitized(n.Scalar()) != n.Scalar())
      v.error(
          n, "sweep",
          fmt::format("expected a name of letters, digits, '.', '_', '-', got {}", node_type(n)));
    else if (const auto why = bad_dir_name(n.Scalar()))
      v.error(n, "sweep", fmt::format("cannot name a directory under out/sweeps/: {}", *why));
    else
      plan.name = n.Scalar();
  } else if (const auto why = bad_dir_name(plan.name)) {
    v.error(root, "sweep",
            fmt::format("the file's stem '{}' cannot name a directory under out/sweeps/: {}; "
                        "give `sweep:`",
                        plan.name, *why));
  }
  const YAML::Node scen = root["scenario"];
  if (!scen.IsDefined())
    v.error(root, "scenario", "missing required key 'scenario' (the base scenario file)");
  else if (!scen.IsScalar() || scen.Scalar().empty())
    v.error(scen, "scenario", fmt::format("expected a file name, got {}", node_type(scen)));
  else {
    fs::path p = scen.Scalar();
    if (p.is_relative()) p = fs::path(source).parent_path() / p;
    plan.scenario = p.lexically_normal().string();
    if (std::error_code ec; !fs::is_regular_file(plan.scenario, ec))
      v.error(scen, "scenario", fmt::format("there is no scenario file {}", plan.scenario));
  }
  for (const auto& [k, val] : v.sets(root["set"], "set")) plan.common.push_back(k + "=" + val);
  for (const auto& s : extra_sets) plan.common.push_back(s);

  // Blocks of points.
  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  std::vector<std::string> origins;  // where each point is given
  const YAML::Node blocks = root["points"];
  if (!blocks.IsDefined() || blocks.IsNull()) {
    points.emplace_back();  // the base scenario alone
    origins.emplace_back("points");
  } else if (!blocks.IsSequence() || blocks.size() == 0) {
    v.error(blocks, "points",
            fmt::format("expected a list of blocks (each a `grid:` or a `list:`), got {}",
                        node_type(blocks)));
  } else {
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const YAML::Node blk = blocks[b];
      const std::string bp = fmt::format("points[{}]", b);
      if (!blk.IsMap()) {
        v.error(blk, bp,
                fmt::format("expected a mapping with `grid:` or `list:`, got {}", node_type(blk)));
        continue;
      }
      for (const auto& kv : blk) {
        const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "?";
        if (k != "grid" && k != "list" && k != "set")
          v.error(kv.first, bp + "." + k,
                  fmt::format("unknown key '{}'; expected grid, list or set", k));
      }
      const auto block_sets = v.sets(blk["set"], bp + ".set");
      const YAML::Node grid = blk["grid"], list = blk["list"];
      if (grid.IsDefined() == list.IsDefined()) {
        v.error(blk, bp,
                grid.IsDefined() ? "give either `grid:` or `list:`, not both"
                                 : "expected `grid:` (key -> list of values) or `list:` (a list "
                                   "of override mappings)");
        continue;
      }
      std::vector<std::vector<std::pair<std::string, std::string>>> combos;
      if (grid.IsDefined()) {
        if (!grid.IsMap() || grid.size() == 0) {
          v.error(grid, bp + ".grid",
                  fmt::format("expected a mapping of key paths to lists of values, got {}",
                              node_type(grid)));
          continue;
        }
        combos.emplace_back();
        bool ok = true;
        for (const auto& kv : grid) {
          const std::string gp = bp + ".grid";
          if (!v.key_path(kv.first, gp)) {
            ok = false;
            continue;
          }
          const std::string k = kv.first.Scalar();
          const YAML::Node vals = kv.second;
          if (!vals.IsSequence() || vals.size() == 0) {
            v.error(vals.IsDefined() && !vals.IsNull() ? vals : kv.first, gp + "." + k,
                    fmt::format("expected a non-empty list of values, got {}", node_type(vals)));
            ok = false;
            continue;
          }
          const double count =
              static_cast<double>(points.size()) +
              static_cast<double>(combos.size()) * static_cast<double>(vals.size());
          if (count > kMaxRuns) {
            v.error(kv.first, gp + "." + k,
                    fmt::format("the points so far make {:g} points, more than the {:g} runs a "
                                "sweep may have",
                                count, kMaxRuns));
            ok = false;
            break;
          }
          std::vector<std::vector<std::pair<std::string, std::string>>> next;
          for (const auto& c : combos)
            for (const auto& x : vals) {
              auto d = c;
              d.emplace_back(k, value_text(x));
              next.push_back(std::move(d));
            }
          combos = std::move(next);
        }
        if (!ok) continue;
      } else {
        if (!list.IsSequence() || list.size() == 0) {
          v.error(list, bp + ".list",
                  fmt::format("expected a non-empty list of override mappings, got {}",
                              node_type(list)));
          continue;
        }
        for (std::size_t j = 0; j < list.size(); ++j) {
          const std::string lp = fmt::format("{}.list[{}]", bp, j);
          if (!list[j].IsMap() && !list[j].IsSequence()) {
            v.error(list[j], lp,
                    fmt::format("expected a mapping of key paths to values, got {}",
                                node_type(list[j])));
            continue;
          }
          combos.push_back(v.sets(list[j], lp));
        }
      }
      const std::string origin = grid.IsDefined() ? bp + ".grid" : bp + ".list";
      for (auto& c : combos) {
        std::vector<std::pair<std::string, std::string>> o = block_sets;
        for (auto& kvp : c) {
          auto it = std::find_if(o.begin(), o.end(), [&](auto& e) { return e.first == kvp.first; });
          if (it != o.end())
            it->second = kvp.second;
          else
            o.push_back(kvp);
        }
        points.push_back(std::move(o));
        origins.push_back(origin);
      }
    }
  }

  // Seeds.
  std::vector<std::uint64_t> seeds;
  std::optional<std::size_t> seed_count;
  const YAML::Node sn = root["seeds"];
  if (!sn.IsDefined() || sn.IsNull()) {
    seed_count = 1;
  } else if (sn.IsScalar()) {
    try {
      const long long c = sn.as<long long>();
      if (c < 1) throw YAML::Exception(sn.Mark(), "");
      seed_count = static_cast<std::size_t>(c);
    } catch (const YAML::Exception&) {
      v.error(sn, "seeds", fmt::format("expected a count of at least 1, got {}", node_type(sn)));
    }
  } else if (sn.IsSequence() && sn.size() > 0) {
    for (std::size_t j = 0; j < sn.size(); ++j) {
      try {
        const long long s = sn[j].as<long long>();
        if (s < 0) throw YAML::Exception(sn[j].Mark(), "");
        if (std::find(seeds.begin(), seeds.end(), static_cast<std::uint64_t>(s)) != seeds.end())
          v.error(sn[j], fmt::format("seeds[{}]", j), fmt::format("seed {} repeats", s));
        seeds.push_back(static_cast<std::uint64_t>(s));
      } catch (const YAML::Exception&) {
        v.error(sn[j], fmt::format("seeds[{}]", j),
                fmt::format("expected a non-negative integer, got {}", node_type(sn[j])));
      }
    }
  } else {
    v.error(sn, "seeds", fmt::format("expected a count or a list of seeds, got {}", node_type(sn)));
  }

  const double n_seeds =
      seed_count ? static_cast<double>(*seed_count) : static_cast<double>(seeds.size());
  if (v.errors().empty() && static_cast<double>(points.size()) * n_seeds > kMaxRuns)
    v.error(sn, "seeds",
            fmt::format("{} points x {:g} seeds = {:g} runs, more than the {:g} a sweep may have",
                        points.size(), n_seeds, static_cast<double>(points.size()) * n_seeds,
                        kMaxRuns));

  if (!v.errors().empty()) {
    std::string msg = fmt::format("{}: the sweep is not valid:", source);
    for (const auto& e : v.errors()) msg += "\n  " + e;
    throw Error(msg);
  }

  // The base scenario with the common overrides: its seed, the base values.
  Scenario base;
  try {
    base = load_scenario(plan.scenario, plan.common);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: the base scenario with the sweep's `set` does not load: {}",
                            source, e.what()));
  }
  if (seed_count)
    for (std::size_t j = 0; j < *seed_count; ++j) seeds.push_back(base.seed + j);

  for (const auto& o : points)
    for (const auto& [k, _] : o)
      if (std::find(plan.keys.begin(), plan.keys.end(), k) == plan.keys.end())
        plan.keys.push_back(k);
  for (const auto& k : plan.keys)
    plan.base_values.push_back(lookup(YAML::Load(base.resolved_yaml), k));

  std::map<std::string, int> last_uses;
  for (const auto& k : plan.keys) ++last_uses[last_component(k)];
  std::map<std::string, std::size_t> names;
  for (std::size_t p = 0; p < points.size(); ++p) {
    SweepPoint pt;
    pt.overrides = points[p];
    for (const auto& [k, val] : pt.overrides) {
      const std::string label = last_uses[last_component(k)] > 1 ? k : last_component(k);
      pt.name += (pt.name.empty() ? "" : "_") + label + "=" + normalized(val);
    }
    pt.name = pt.name.empty() ? "base" : sanitized(pt.name);
    if (const auto why = bad_dir_name(pt.name))
      throw Error(
          fmt::format("{}: {}: point {} ({}) cannot be a directory's name: {}; shorten "
                      "its values or keys",
                      source, origins[p], p, pt.name, *why));
    if (const auto [it, fresh] = names.emplace(pt.name, p); !fresh)
      throw Error(fmt::format("{}: points: point {} ({}) repeats point {}", source, p, pt.name,
                              it->second));
    plan.points.push_back(std::move(pt));
  }
  for (std::size_t p = 0; p < plan.points.size(); ++p)
    for (const auto s : seeds)
      plan.runs.push_back({p, s, fmt::format("runs/{}/seed={}", plan.points[p].name, s)});
  return plan;
}

// ---------------------------------------------------------------- records

const char* status_name(SweepStatus s) {
  switch (s) {
    case SweepStatus::pending: return "pending";
    case SweepStatus::ok: return "ok";
    case SweepStatus::not_reached: return "t_c_not_reached";
    case SweepStatus::failed: return "failed";
    case SweepStatus::stopped: return "stopped";
  }
  return "?";
}

std::string record_yaml(const SweepRecord& r) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "status" << YAML::Value << status_name(r.status);
  out << YAML::Key << "error" << YAML::Value << YAML::DoubleQuoted << r.error;
  out << YAML::Key << "stop" << YAML::Value << YAML::DoubleQuoted << r.stop;
  out << YAML::Key << "wall_time" << YAML::Value << fmt::format("{}", r.wall_s);
  out << YAML::Key << "results" << YAML::Value << YAML::BeginMap;
  for (std::size_t q = 0; q < kSweepQuantities.size(); ++q) {
    out << YAML::Key << kSweepQuantities[q] << YAML::Value;
    if (r.values[q])
      out << fmt::format("{}", *r.values[q]);
    else
      out << YAML::Null;
  }
  out << YAML::EndMap;
  out << YAML::Key << "sets" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : r.sets) out << YAML::DoubleQuoted << s;
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

SweepRecord parse_record(const std::string& yaml) {
  SweepRecord r;
  try {
    const YAML::Node n = YAML::Load(yaml);
    const std::string s = n["status"].as<std::string>();
    bool found = false;
    for (auto st : {SweepStatus::pending, SweepStatus::ok, SweepStatus::not_reached,
                    SweepStatus::failed, SweepStatus::stopped})
      if (s == status_name(st)) {
        r.status = st;
        found = true;
      }
    if (!found) throw Error(fmt::format("unknown status '{}'", s));
    r.error = n["error"].as<std::string>("");
    r.stop = n["stop"].as<std::string>("");  // absent in the records of earlier versions
    r.wall_s = n["wall_time"].as<double>(0.0);
    const YAML::Node res = n["results"];
    for (std::size_t q = 0; q < kSweepQuantities.size(); ++q) {
      const YAML::Node x = res[kSweepQuantities[q]];
      if (x.IsDefined() && !x.IsNull()) r.values[q] = x.as<double>();
    }
    for (const auto& s2 : n["sets"]) r.sets.push_back(s2.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("not a sweep run record: {}", e.what()));
  }
  return r;
}

// ---------------------------------------------------------------- results.csv

std::string results_csv(const SweepPlan& plan, const std::vector<SweepRecord>& records) {
  static const std::set<std::string> with_se = {"k11", "beta", "t_c", "t_c11"};
  std::string h = "kind,point,seed";
  for (const auto& k : plan.keys) {
    h += ',';
    h += csv_field(k);
  }
  h += ",status,stop,n_runs,n_t_c";
  for (const char* q : kSweepQuantities) {
    h += fmt::format(",{}", q);
    if (with_se.count(q)) h += fmt::format(",{}_se", q);
  }
  h += ",wall_time,dir,error\n";
  std::string body;
  auto finished = [](SweepStatus s) {
    return s == SweepStatus::ok || s == SweepStatus::not_reached;
  };
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const SweepRecord& r = records.at(i);
    std::string row = fmt::format("run,{},{}", csv_field(plan.points[plan.runs[i].point].name),
                                  plan.runs[i].seed);
    for (std::size_t k = 0; k < plan.keys.size(); ++k) {
      row += ',';
      row += csv_field(plan.value(i, k));
    }
    row += fmt::format(",{},{},{},{}", status_name(r.status), csv_field(r.stop),
                       finished(r.status) ? 1 : 0, r.status == SweepStatus::ok ? 1 : 0);
    for (std::size_t q = 0; q < kSweepQuantities.size(); ++q) {
      row += ',';
      row += number(r.values[q]);
      if (with_se.count(kSweepQuantities[q])) row += ",";
    }
    row += fmt::format(",{},{},{}\n", r.status == SweepStatus::pending ? "" : number(r.wall_s),
                       csv_field(plan.runs[i].dir), csv_field(r.error));
    body += row;
  }
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < plan.runs.size(); ++i)
      if (plan.runs[i].point == p) idx.push_back(i);
    std::size_t n_ok = 0, n_fin = 0, n_failed = 0, n_pending = 0;
    double wall = 0;
    for (auto i : idx) {
      const auto s = records[i].status;
      n_ok += s == SweepStatus::ok;
      n_fin += finished(s);
      n_failed += s == SweepStatus::failed;
      n_pending += s == SweepStatus::pending || s == SweepStatus::stopped;
      if (s != SweepStatus::pending) wall += records[i].wall_s;
    }
    const char* status = n_pending                          ? "pending"
                         : n_ok == idx.size()               ? "ok"
                         : n_failed == idx.size()           ? "failed"
                         : n_fin == idx.size() && n_ok == 0 ? "t_c_not_reached"
                                                            : "partial";
    std::string row = fmt::format("point,{},", csv_field(plan.points[p].name));
    for (std::size_t k = 0; k < plan.keys.size(); ++k) {
      row += ',';
      row += csv_field(plan.value(idx.front(), k));
    }
    row += fmt::format(",{},,{},{}", status, n_fin, n_ok);
    for (std::size_t q = 0; q < kSweepQuantities.size(); ++q) {
      std::vector<double> xs;
      for (auto i : idx)
        if (finished(records[i].status) && records[i].values[q])
          xs.push_back(*records[i].values[q]);
      std::optional<double> mean, se;
      if (!xs.empty()) {
        double s = 0;
        for (double x : xs) s += x;
        mean = s / static_cast<double>(xs.size());
        if (xs.size() > 1) {
          double ss = 0;
          for (double x : xs) ss += (x - *mean) * (x - *mean);
          se = std::sqrt(ss / static_cast<double>(xs.size() - 1)) /
               std::sqrt(static_cast<double>(xs.size()));
        }
      }
      row += ',';
      row += number(mean);
      if (with_se.count(kSweepQuantities[q])) {
        row += ',';
        row += number(se);
      }
    }
    std::string dir = plan.runs[idx.front()].dir;
    dir = dir.substr(0, dir.rfind('/'));
    row += fmt::format(",{},{},\n", number(wall), csv_field(dir));
    body += row;
  }
  return h + body;
}

// ---------------------------------------------------------------- the sweep

Sweep::Sweep(SweepPlan plan, SweepOptions opt, std::shared_ptr<spdlog::logger> log)
    : plan_(std::move(plan)),
      opt_(std::move(opt)),
      log_(log ? std::move(log) : spdlog::default_logger()),
      records_(plan_.runs.size()),
      start_(std::chrono::steady_clock::now()) {
  out_ = opt_.out_dir.empty() ? (fs::path("out") / "sweeps" / plan_.name).string() : opt_.out_dir;
}

void Sweep::scan() {
  std::lock_guard lock(mutex_);
  std::error_code ec;
  fs::create_directories(out_, ec);
  if (ec) throw Error(fmt::format("cannot create the sweep directory {}: {}", out_, ec.message()));
  queue_.clear();
  next_ = 0;
  done_before_ = 0;
  std::size_t failed_before = 0;
  for (std::size_t i = 0; i < plan_.runs.size(); ++i) {
    const fs::path dir = fs::path(out_) / plan_.runs[i].dir;
    std::optional<SweepRecord> r;
    if (present(dir / kRecordFile)) {
      try {
        std::ifstream in(dir / kRecordFile);
        std::stringstream ss;
        ss << in.rdbuf();
        r = parse_record(ss.str());
      } catch (const Error& e) {
        log_->warn("{}: {}; the run is done again", (dir / kRecordFile).string(), e.what());
      }
    }
    bool keep = false;
    if (r && r->sets == plan_.sets(i)) {
      if (r->status == SweepStatus::ok || r->status == SweepStatus::not_reached)
        keep = present(dir / "summary.yaml");
      else if (r->status == SweepStatus::failed)
        keep = !opt_.retry_failed;
    } else if (r) {
      log_->info("{}: made with other overrides than the sweep gives now; the run is done again",
                 dir.string());
    }
    if (keep) {
      records_[i] = *r;
      ++done_before_;
      failed_before += r->status == SweepStatus::failed;
    } else {
      records_[i] = SweepRecord{};
      queue_.push_back(i);
    }
  }
  log_->info("sweep {}: {} runs ({} points x {} seeds) in {}; {} finished earlier{}, {} to run",
             plan_.name, plan_.runs.size(), plan_.points.size(),
             plan_.points.empty() ? 0 : plan_.runs.size() / plan_.points.size(), out_, done_before_,
             failed_before
                 ? fmt::format(" ({} failed: --retry-failed runs them again)", failed_before)
                 : "",
             queue_.size());
  write_atomically(fs::path(out_) / "results.csv", results_csv(plan_, records_));
}

std::optional<std::size_t> Sweep::take() {
  std::lock_guard lock(mutex_);
  if (stop_ || next_ >= queue_.size()) return std::nullopt;
  return queue_[next_++];
}

void Sweep::stop() {
  std::lock_guard lock(mutex_);
  stop_ = true;
}

bool Sweep::stopped() const {
  std::lock_guard lock(mutex_);
  return stop_;
}

SweepRecord Sweep::execute(std::size_t i) const {
  const SweepRun& run = plan_.runs.at(i);
  const fs::path dir = fs::path(out_) / run.dir;
  SweepRecord r;
  r.sets = plan_.sets(i);
  std::error_code ec;
  fs::remove(dir / kRecordFile, ec);
  const auto t0 = std::chrono::steady_clock::now();
  log_->info("run {} of {}: {} seed={} in {}", i + 1, plan_.runs.size(),
             plan_.points[run.point].name, run.seed, dir.string());
  try {
    const Scenario sc = load_scenario(plan_.scenario, r.sets);
    RunOptions o;
    o.out_dir = dir.string();
    o.progress = opt_.progress;
    o.resume = present(dir / "checkpoint.h5");
    o.overwrite = !o.resume;  // the scan decided this run is to be done again
    RunResult res;
    try {
      res = run_scenario(sc, o);
    } catch (const Error& e) {
      if (!o.resume || std::string(e.what()).rfind("--resume:", 0) != 0) throw;
      log_->warn("{}: cannot continue the run there ({}); starting it afresh", dir.string(),
                 e.what());
      fs::remove(dir / "checkpoint.h5", ec);
      o.resume = false;
      o.overwrite = true;
      res = run_scenario(sc, o);
    }
    if (!res.complete) {
      r.status = SweepStatus::stopped;
      return r;
    }
    r.stop = res.stop_reason;
    for (std::size_t q = 0; q < kSweepQuantities.size(); ++q) {
      const SummaryEntry* e = find_entry(res.summary, kSweepQuantities[q]);
      if (!e) continue;
      if (const double* d = std::get_if<double>(&e->value))
        r.values[q] = *d;
      else if (const std::int64_t* n = std::get_if<std::int64_t>(&e->value))
        r.values[q] = static_cast<double>(*n);
    }
    if (r.values[quantity("t_c")]) {
      r.status = SweepStatus::ok;
    } else {
      r.status = SweepStatus::not_reached;
      const SummaryEntry* why = find_entry(res.summary, "t_c_reached");
      if (!why) why = find_entry(res.summary, "kinetics_applicable");
      r.error = why && !why->note.empty() ? why->note : "t_c not reached";
    }
    const SummaryEntry* w = find_entry(res.summary, "wall_time");
    const double* ws = w ? std::get_if<double>(&w->value) : nullptr;
    r.wall_s =
        ws ? *ws : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const std::exception& e) {
    r.status = SweepStatus::failed;
    r.error = e.what();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log_->error("run {} of {} ({} seed={}) failed: {}", i + 1, plan_.runs.size(),
                plan_.points[run.point].name, run.seed, e.what());
  }
  try {
    fs::create_directories(dir, ec);
    write_atomically(dir / kRecordFile, record_yaml(r));
  } catch (const Error& e) {
    log_->error("{}; the run will be done again when the sweep is launched again", e.what());
  }
  return r;
}

void Sweep::record(std::size_t i, const SweepRecord& r, const std::string& who) {
  std::lock_guard lock(mutex_);
  records_.at(i) = r;
  ++done_now_;
  const std::size_t done = done_before_ + done_now_, n = plan_.runs.size();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = elapsed / static_cast<double>(done_now_) * static_cast<double>(n - done);
  const auto& tc = r.values[quantity("t_c")];
  const auto& k11 = r.values[quantity("k11")];
  const auto& t_reached = r.values[quantity("t_reached")];
  log_->info("[{}/{}] {} seed={}: {}{}{}{} ({:.1f} s{}); ETA {}", done, n,
             plan_.points[plan_.runs[i].point].name, plan_.runs[i].seed, status_name(r.status),
             r.stop == "plateau" && t_reached
                 ? fmt::format(", n_p levelled off at t = {:.4g} s", *t_reached)
                 : "",
             tc ? fmt::format(", t_c = {:.4g} s", *tc) : "",
             k11 ? fmt::format(", k11 = {:.4g} m^3/s", *k11) : "", r.wall_s,
             who.empty() ? "" : ", " + who, done == n ? "0s" : duration_text(eta));
  try {
    write_atomically(fs::path(out_) / "results.csv", results_csv(plan_, records_));
  } catch (const Error& e) {
    log_->error("{}", e.what());
  }
}

void Sweep::write_results() const {
  std::lock_guard lock(mutex_);
  write_atomically(fs::path(out_) / "results.csv", results_csv(plan_, records_));
}

std::size_t Sweep::count(SweepStatus s) const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(records_.begin(), records_.end(), [&](auto& r) { return r.status == s; }));
}

int Sweep::exit_code() const {
  if (stopped() || count(SweepStatus::pending) > 0) return 130;
  return count(SweepStatus::failed) > 0 ? 3 : 0;
}

void Sweep::log_summary() const {
  const auto n_left = count(SweepStatus::pending);
  log_->info("sweep {}: {} ok, {} t_c not reached, {} failed, {} not run; {}/results.csv{}",
             plan_.name, count(SweepStatus::ok), count(SweepStatus::not_reached),
             count(SweepStatus::failed), n_left, out_,
             n_left ? "; launch it again to continue" : "");
}

int run_sweep_serial(Sweep& sweep) {
  sweep.scan();
  while (const auto i = sweep.take()) {
    const SweepRecord r = sweep.execute(*i);
    if (r.status == SweepStatus::stopped) {
      sweep.stop();
      break;
    }
    sweep.record(*i, r);
  }
  sweep.write_results();
  sweep.log_summary();
  return sweep.exit_code();
}

}  // namespace coagulum
