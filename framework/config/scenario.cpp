#include "framework/config/scenario.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "framework/api/domain.hpp"
#include "framework/api/error.hpp"
#include "framework/api/integrator.hpp"
#include "framework/api/registry.hpp"
#include "framework/config/compose.hpp"

namespace coagulum {

bool Scenario::has_interaction(const std::string& name) const {
  return std::any_of(interactions.begin(), interactions.end(),
                     [&](const auto& p) { return p.first == name; });
}

const Params& Scenario::interaction(const std::string& name) const {
  for (const auto& [n, p] : interactions)
    if (n == name) return p;
  throw Error(fmt::format("internal: scenario has no interaction '{}'", name));
}

Schema run_schema() {
  Schema s;
  s.params = {positive("t_end", "s", 1e-6, "simulated time to reach"),
              positive("sample_dt", "s", 4e-10, "sampling interval")};
  ParamSpec every = ranged("checkpoint_every", "samples", 100, 1, 1e15,
                           "write a checkpoint every this many samples (and at the end)");
  every.integer = true;
  ParamSpec frames = ranged("trajectory_every", "samples", 1, 1, 1e15,
                            "write positions, velocities and aggregates every this many samples "
                            "(the observables every sample)");
  frames.integer = true;
  s.params.push_back(every);
  s.params.push_back(frames);
  return s;
}

Schema run_strain_schema() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec strain_end = optional_ranged("strain_end", "-", 0, inf,
                                         "run length in strain units G t, in place of t_end "
                                         "(t_end = strain_end / G)");
  strain_end.min_exclusive = true;
  ParamSpec sample_strain = optional_ranged("sample_strain", "-", 0, inf,
                                            "sampling interval in strain units G t, in place of "
                                            "sample_dt (sample_dt = sample_strain / G)");
  sample_strain.min_exclusive = true;
  Schema s;
  s.params = {strain_end, sample_strain};
  return s;
}

Schema run_stop_schema() {
  const double inf = std::numeric_limits<double>::infinity();
  ParamSpec window = optional_ranged("plateau_window", "s", 0, inf,
                                     "n_p has levelled off when it changed by at most "
                                     "plateau_tolerance over this much simulated time");
  window.min_exclusive = true;
  ParamSpec strain = optional_ranged("plateau_strain", "-", 0, inf,
                                     "the same window in strain units G t, in place of "
                                     "plateau_window");
  strain.min_exclusive = true;
  ParamSpec tolerance = ranged("plateau_tolerance", "-", 0.02, 0, 1,
                               "largest (max n_p - min n_p) / max n_p over the window that "
                               "counts as levelled off");
  tolerance.max_exclusive = true;
  ParamSpec rise = ranged("min_rise", "-", 0.5, 0, 1,
                          "the stop fires only once n_p has risen by at least this fraction of "
                          "N above its first sample (a stable dispersion runs to t_end)");
  rise.min_exclusive = true;
  Schema s;
  s.params = {window, strain, tolerance, rise};
  return s;
}

Schema analysis_schema() {
  const double inf = std::numeric_limits<double>::infinity();
  auto fraction = [](std::string name, double def, std::string doc) {
    ParamSpec p = ranged(std::move(name), "-", def, 0, 1, std::move(doc));
    p.min_exclusive = true;
    return p;
  };
  Schema s;
  s.params = {optional_ranged("h_bond", "m", -inf, inf,
                              "bonded when the surface gap is below this (default: the contact "
                              "model's h_x)"),
              fraction("lag_fraction", 0.05,
                       "lag line: samples before n_p first reaches this "
                       "fraction of max n_p"),
              fraction("growth_lo", 0.2, "growth line: from this fraction of max n_p"),
              fraction("growth_hi", 0.8, "growth line: up to this fraction of max n_p"),
              non_negative("smooth_window", "s", 0.0,
                           "width of the smoother of d n_p2/dt (0: chosen from the data)"),
              non_negative("plateau_slope_fraction", "-", 0.1,
                           "t_c is reached when the final slope of n_p is at most this fraction "
                           "of the growth slope")};
  return s;
}

Schema integrator_section_schema() {
  Schema s;
  s.strings = {{"kind",
                {},
                "verlet",
                "the integrator plug-in, whose own keys follow; the whole section may be left "
                "out"}};
  return s;
}

Schema initial_schema(const std::string& kind) {
  Schema s;
  s.strings = {{"kind",
                {"random", "file", "seeded"},
                "random",
                "how the scene starts: the domain's random placement, a given configuration, or "
                "random placement around seed aggregates"}};
  auto count = [](std::string name, double def, double min, std::string doc) {
    ParamSpec p = ranged(std::move(name), "-", def, min, 1e9, std::move(doc));
    p.integer = true;
    return p;
  };
  if (kind == "file") {
    s.strings.push_back({"file",
                         {},
                         std::nullopt,
                         "an H5MD trajectory of coagulum (.h5) or a CSV of positions (.csv); "
                         "relative to the scenario's directory"});
    s.strings.push_back({"velocities",
                         {"fluid", "file"},
                         "fluid",
                         "velocities and spins: the fluid's at each centre, or the file's"});
    ParamSpec frame = ranged("frame", "-", -1, -1e15, 1e15,
                             "the H5MD frame to start from; negative counts from the end (-1: "
                             "the last)");
    frame.integer = true;
    s.params = {frame, optional_ranged("min_gap", "m", 0, std::numeric_limits<double>::infinity(),
                                       "least surface gap between particles not in contact and "
                                       "from a wall (default: the domain's min_gap)")};
  } else if (kind == "seeded") {
    s.params = {count("doublets", 0, 0, "seed aggregates of two particles"),
                count("triplets", 0, 0, "seed aggregates of three particles"),
                count("clusters", 0, 0, "seed aggregates of cluster_size particles"),
                count("cluster_size", 4, 2, "particles in each of the clusters")};
    s.strings.push_back({"shape",
                         {"compact", "chain"},
                         "compact",
                         "shape of the triplets and clusters: closest packed, or a straight "
                         "row"});
  }
  return s;
}

Schema numerics_schema() {
  Schema s;
  ParamSpec table = ranged("pair_table", "intervals", 256, 0, 65536,
                           "tabulate the non-contact pair force (cubic Hermite, this many "
                           "intervals per octave of h - h_x from 0.05 nm); 0: analytic");
  table.integer = true;
  ParamSpec skin = ranged("neighbor_skin", "R_p", 0, 0, 1,
                          "the neighbour list's skin; 0: adaptive (from 0.05 R_p, set at each "
                          "build so that a list lasts about 250 evaluations, within "
                          "0.02-0.5 R_p)");
  s.params = {table, skin};
  return s;
}

namespace {

// Every sample is kept in memory for the kinetic analysis (tens of bytes each)
// and is a row of the trajectory's observables.
constexpr double kMaxSamples = 1e8;
// A run of more steps would not end in weeks even for two particles, and its
// step times t0 + k dt would be rounded by more than 2e-4 dt.
constexpr double kMaxSteps = 1e12;

// Where to report a problem with map[key]: the value, or the key when the value
// is empty (the mark of an empty value lies after the key, often on the next line).
YAML::Node place(const YAML::Node& map, const std::string& key) {
  const YAML::Node v = map[key];
  if (!v.IsDefined() || !v.IsNull()) return v;
  for (const auto& kv : map)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first;
  return v;
}

const char* node_type(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing";
    default: return "an undefined value";
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class Validator {
 public:
  Validator(std::string source, std::set<std::string> overridden)
      : source_(std::move(source)), overridden_(std::move(overridden)) {}

  std::string where(const YAML::Node& n, const std::string& path) const {
    for (const auto& o : overridden_)
      if (path == o || path.rfind(o + ".", 0) == 0 || path.rfind(o + "[", 0) == 0)
        return fmt::format("--set {}", o);
    if (n.IsDefined() && !n.Mark().is_null())
      return fmt::format("{}:{}:{}", source_, n.Mark().line + 1, n.Mark().column + 1);
    // A section or key that only an override created has no place in the file.
    for (const auto& o : overridden_)
      if (o.rfind(path + ".", 0) == 0) return fmt::format("--set {}", o);
    return source_;
  }
  void error(const YAML::Node& n, const std::string& path, const std::string& msg) {
    errors_.push_back(fmt::format("{}: {}: {}", where(n, path), path, msg));
  }
  const std::vector<std::string>& errors() const { return errors_; }

  // The name of a mapping's key, or nothing (reported) when the key is not a
  // name or repeats one given earlier in the same mapping.
  std::optional<std::string> key(const YAML::Node& k, const std::string& parent,
                                 std::map<std::string, YAML::Mark>& seen) {
    if (!k.IsScalar()) {
      error(k, parent.empty() ? "(top level)" : parent,
            fmt::format("expected a key name, got {}", node_type(k)));
      return std::nullopt;
    }
    const std::string name = k.Scalar();
    const auto [it, fresh] = seen.emplace(name, k.Mark());
    if (!fresh) {
      error(k, parent.empty() ? name : parent + "." + name,
            it->second.is_null() ? fmt::format("duplicate key '{}'", name)
                                 : fmt::format("duplicate key '{}' (first given at line {})", name,
                                               it->second.line + 1));
      return std::nullopt;
    }
    return name;
  }

  // Checks a mapping against a schema; fills defaults; records the resolved values.
  // `at` is where to report what concerns the section as a whole (keys that
  // exclude each other); by default the section itself.
  Params section(const YAML::Node& node, const std::string& path, const Schema& schema,
                 YAML::Node resolved, const std::set<std::string>& skip = {},
                 const YAML::Node& at = YAML::Node()) {
    Params out;
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      error(node, path, fmt::format("expected a mapping of keys, got {}", node_type(node)));
      return out;
    }
    std::map<std::string, YAML::Mark> seen;
    if (node.IsMap())
      for (const auto& kv : node) {
        const auto name = this->key(kv.first, path, seen);
        if (!name) continue;
        const std::string& key = *name;
        const std::string kpath = path + "." + key;
        const YAML::Node& v = kv.second;
        if (skip.count(key)) continue;
        if (const ParamSpec* spec = schema.find(key)) {
          const bool unitless = spec->unit == "-";
          const std::string unit = unitless ? "dimensionless" : spec->unit;
          if (!v.IsScalar()) {
            error(v.IsNull() ? kv.first : v, kpath,
                  fmt::format("expected a number ({}), got {}", unit, node_type(v)));
            continue;
          }
          double x;
          try {
            x = v.as<double>();
          } catch (const YAML::Exception&) {
            error(v, kpath, fmt::format("expected a number ({}), got '{}'", unit, v.Scalar()));
            continue;
          }
          if (!spec->in_range(x)) {
            error(v, kpath,
                  fmt::format("{} is out of range: expected {} in {}{} ({})", v.Scalar(),
                              spec->integer ? "an integer" : "a value", spec->range_text(),
                              unitless ? "" : " " + spec->unit, spec->doc));
            continue;
          }
          out.set(key, x);
          resolved[key] = x;
        } else if (const StringSpec* str = schema.find_string(key)) {
          if (!v.IsScalar()) {
            error(v.IsNull() ? kv.first : v, kpath,
                  fmt::format("expected a name, got {}", node_type(v)));
            continue;
          }
          const auto& allowed = str->allowed;
          if (!allowed.empty() &&
              std::find(allowed.begin(), allowed.end(), v.Scalar()) == allowed.end()) {
            error(v, kpath, fmt::format("'{}' is not one of: {}", v.Scalar(), join(allowed)));
            continue;
          }
          out.set_str(key, v.Scalar());
          resolved[key] = v.Scalar();
        } else {
          std::vector<std::string> known;
          for (const auto& p : schema.params) known.push_back(p.name);
          for (const auto& k : schema.strings) known.push_back(k.name);
          for (const auto& k : skip) known.push_back(k);
          error(
              kv.first, kpath,
              fmt::format("unknown key '{}'; expected {}", key,
                          known.empty() ? std::string("no keys here") : "one of: " + join(known)));
        }
      }
    for (const auto& p : schema.params)
      if (!p.alternative.empty() && seen.count(p.name) && seen.count(p.alternative))
        error(at.IsDefined() ? at : node, path,
              fmt::format("give {} or {}, not both", p.name, p.alternative));
    for (const auto& p : schema.params) {
      if (seen.count(p.name)) continue;
      if (!p.alternative.empty() && seen.count(p.alternative)) continue;  // given in its place
      if (p.required())
        error(node, path + "." + p.name,
              fmt::format("missing required key '{}' ({}, {})", p.name, p.unit, p.doc));
      else if (p.default_value) {
        out.set(p.name, *p.default_value);
        if (p.alternative.empty()) resolved[p.name] = *p.default_value;
      }
    }
    // A name's default is filled in but not written into the resolved
    // scenario, which records the names the file gives (as it always has, so
    // that earlier runs' scenarios compare equal on --resume).
    for (const auto& p : schema.strings) {
      if (seen.count(p.name)) continue;
      if (p.required())
        error(node, path + "." + p.name,
              fmt::format("missing required key '{}' ({})", p.name, p.doc));
      else if (p.default_value)
        out.set_str(p.name, *p.default_value);
    }
    return out;
  }

  // The plug-in that `path.kind` names, which must be of the given kind.
  // `at` is where to report a section that is not a mapping (see place()).
  const PluginInfo* kind(const YAML::Node& node, const YAML::Node& at, const std::string& path,
                         PluginKind want) {
    if (!node.IsMap()) {
      error(at, path, fmt::format("expected a mapping with a 'kind', got {}", node_type(node)));
      return nullptr;
    }
    const YAML::Node k = node["kind"];
    if (!k.IsDefined()) {
      error(node, path + ".kind",
            fmt::format("missing required key 'kind' (one of: {})", names(want)));
      return nullptr;
    }
    if (!k.IsScalar()) {
      error(k, path + ".kind", fmt::format("expected a name, got {}", node_type(k)));
      return nullptr;
    }
    const PluginInfo* info = Registry::global().find(k.Scalar());
    if (!info) {
      error(
          k, path + ".kind",
          fmt::format("unknown {} '{}'; registered: {}", kind_name(want), k.Scalar(), names(want)));
      return nullptr;
    }
    if (info->kind != want) {
      error(k, path + ".kind",
            fmt::format("'{}' is a {} plug-in, not a {}; registered: {}", k.Scalar(),
                        kind_name(info->kind), kind_name(want), names(want)));
      return nullptr;
    }
    return info;
  }

  static std::string names(PluginKind want) {
    std::vector<std::string> v;
    for (const PluginInfo* p : Registry::global().all())
      if (p->kind == want) v.push_back(p->name);
    return join(v);
  }

 private:
  std::string source_;
  std::set<std::string> overridden_;
  std::vector<std::string> errors_;
};

// Applies `a.b.c=value` to the tree; the value is parsed as YAML.
void apply_override(YAML::Node& root, const std::string& o) {
  const auto eq = o.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(fmt::format("--set {}: expected KEY.PATH=VALUE", o));
  const std::string path = o.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(o.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("--set {}: the value is not valid YAML: {}", o, e.msg));
  }
  std::vector<std::string> keys;
  for (std::size_t begin = 0;;) {
    const std::size_t dot = path.find('.', begin);
    keys.push_back(path.substr(begin, dot == std::string::npos ? dot : dot - begin));
    if (keys.back().empty()) throw Error(fmt::format("--set {}: empty key in '{}'", o, path));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = cur[keys[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap())
      throw Error(fmt::format("--set {}: '{}' is not a mapping in the scenario", o, keys[i]));
    if (!next.IsDefined() || next.IsNull()) cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = cur[keys[i]];
    cur.reset(child);
  }
  cur[keys.back()] = value;
}

// Where each document of a YAML text starts, and where its root node is.
struct DocumentMarks : YAML::EventHandler {
  std::vector<YAML::Mark> starts, roots;
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}
  void node(const YAML::Mark& m) {
    if (roots.size() < starts.size()) roots.push_back(m);
  }
};

// Why a scenario name cannot be a directory of its own (empty when it can).
std::string name_problem(const std::string& name) {
  if (name.empty()) return "the name is empty";
  if (name == "." || name == "..") return fmt::format("'{}' is not a name", name);
  if (name.size() > 255) return fmt::format("the name is {} bytes long, at most 255", name.size());
  for (const char c : name) {
    if (c == '/') return "the name contains '/'";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return fmt::format("the name contains the control character {:#04x}",
                         static_cast<unsigned char>(c));
  }
  return {};
}

// The `initial` section (MODEL.md §10), when the scenario has one: the keys of
// its kind, and a file looked for beside the scenario, then in the working
// directory, recorded by its absolute path.
void parse_initial(Validator& v, const YAML::Node& root, const std::string& source, Scenario& sc,
                   YAML::Node& res) {
  const YAML::Node node = root["initial"];
  if (!node.IsDefined()) return;
  std::string kind = "random";
  if (node.IsMap() && node["kind"].IsDefined() && node["kind"].IsScalar())
    kind = node["kind"].Scalar();
  if (kind != "random" && kind != "file" && kind != "seeded") kind = "random";  // reported below
  res["initial"] = YAML::Node(YAML::NodeType::Map);
  sc.initial = v.section(node, "initial", initial_schema(kind), res["initial"]);
  if (!sc.initial.has_str("kind")) return;
  res["initial"]["kind"] = sc.initial.str("kind");
  if (kind == "seeded" && v.errors().empty() &&
      sc.initial["doublets"] + sc.initial["triplets"] + sc.initial["clusters"] == 0)
    v.error(node, "initial",
            "kind seeded asks for no seed aggregates: give initial.doublets, initial.triplets "
            "or initial.clusters (or kind random)");
  if (kind != "file" || !sc.initial.has_str("file")) return;
  namespace fs = std::filesystem;
  const YAML::Node at = node["file"];
  const fs::path name = sc.initial.str("file");
  std::error_code ec;
  std::vector<std::string> tried;
  if (name.is_relative() && fs::is_regular_file(source, ec))
    tried.push_back((fs::absolute(source, ec).parent_path() / name).lexically_normal().string());
  if (const auto p = fs::absolute(name, ec).lexically_normal().string();
      std::find(tried.begin(), tried.end(), p) == tried.end())
    tried.push_back(p);
  const auto found = std::find_if(tried.begin(), tried.end(),
                                  [&](const std::string& p) { return fs::exists(p, ec); });
  const std::string ext = name.extension().string();
  if (name.empty())
    v.error(at, "initial.file", "expected a file name, got an empty string");
  else if (found == tried.end())
    v.error(at, "initial.file",
            fmt::format("no such file '{}' (looked for {})", name.string(), join(tried)));
  else if (fs::is_directory(*found, ec))
    v.error(at, "initial.file", fmt::format("'{}' is a directory, not a file", *found));
  else if (ext != ".h5" && ext != ".hdf5" && ext != ".h5md" && ext != ".csv")
    v.error(at, "initial.file",
            fmt::format("'{}': expected an H5MD trajectory (.h5, .hdf5, .h5md) or a CSV file "
                        "(.csv), by its extension",
                        name.string()));
  else {
    sc.initial.set_str("file", *found);
    res["initial"]["file"] = *found;
  }
  if (ext == ".csv" && node.IsMap() && node["frame"].IsDefined())
    v.error(node["frame"], "initial.frame", "a CSV file holds one configuration: no frame to pick");
}

}  // namespace

const char* builtin_scenario_text() {
  return R"(scenario: two_particles
seed: 7
material: { R_p: 50e-9, rho_p: 1050, E: 40e6, nu: 0.2, gamma: 3e-3 }
fluid:    { eta_F: 1.0e-3, T: 298.15, eps_r: 78.5 }
domain:   { kind: free, h0: 250e-9, Pe: 10 }
interactions:
  vdw:    { A_H: 1.3e-20, h_cut: 200e-9 }
  edl:    { psi0: -0.040, kappa_inv: 1e-9, h_cut: 30e-9 }
  jkr_shifted: {}
  normal_dissipation: { alpha_f: 0.34 }
integrator: { kind: verlet, dt: 1e-11 }
run:      { t_end: 1.0e-6, sample_dt: 1e-8 }
)";
}

std::string read_input_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(fmt::format("{}: is a directory, not a {} file", path, what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the {} file", path, what));
  std::string text;
  char buf[65536];
  while (text.size() <= kMaxInputFileBytes && in.read(buf, sizeof buf))
    text.append(buf, sizeof buf);
  if (in.bad()) throw Error(fmt::format("{}: cannot read the {} file", path, what));
  if (text.size() <= kMaxInputFileBytes) text.append(buf, static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxInputFileBytes)
    throw Error(fmt::format("{}: the {} file is larger than {} MiB, the most a {} file may hold",
                            path, what, kMaxInputFileBytes >> 20, what));
  return text;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scenario(read_input_file(path, "scenario"), path, overrides);
}

Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides) {
  // The documents are counted on the parser's events, not with YAML::LoadAll:
  // yaml-cpp 0.7's LoadAll never returns on a token that no document can start
  // with (`[],`), making an empty document of it again and again without
  // consuming it.
  DocumentMarks docs;
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(docs)) {
      const auto& s = docs.starts;
      if (s.size() > 1 && s.back().pos == s[s.size() - 2].pos)
        throw Error(fmt::format("{}:{}:{}: YAML syntax error: unexpected '{}'", source,
                                s.back().line + 1, s.back().column + 1,
                                text.at(static_cast<std::size_t>(s.back().pos))));
    }
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(fmt::format("{}:{}:{}: YAML syntax error: {}", source, e.mark.line + 1,
                            e.mark.column + 1, e.msg));
  }
  if (docs.starts.size() > 1) {
    const YAML::Mark m = docs.roots[1];
    throw Error(fmt::format("{}{}: expected one YAML document, found {} (separated by '---')",
                            source, m.is_null() ? "" : fmt::format(":{}", m.line + 1),
                            docs.starts.size()));
  }
  if (!root.IsMap())
    throw Error(fmt::format("{}: expected a mapping of sections at the top, got {}{}", source,
                            node_type(root), root.IsNull() ? " (is the file empty?)" : ""));
  std::set<std::string> overridden;
  for (const auto& o : overrides) {
    apply_override(root, o);
    overridden.insert(o.substr(0, o.find('=')));
  }

  Validator v(source, overridden);
  Scenario sc;
  sc.source = source;
  YAML::Node res(YAML::NodeType::Map);

  const std::set<std::string> sections = {"scenario", "seed",         "material", "fluid",
                                          "domain",   "interactions", "initial",  "integrator",
                                          "run",      "plugins",      "analysis", "numerics"};
  std::map<std::string, YAML::Mark> top_keys;
  for (const auto& kv : root) {
    const auto name = v.key(kv.first, "", top_keys);
    if (!name) continue;
    const std::string& key = *name;
    if (!sections.count(key))
      v.error(kv.first, key,
              fmt::format("unknown section '{}'; expected one of: scenario, seed, material, fluid, "
                          "domain, interactions, initial, integrator, run, plugins, analysis, "
                          "numerics",
                          key));
  }

  // Out-of-tree plug-ins first, so that the names they register are known.
  if (const YAML::Node libs = root["plugins"]; libs.IsDefined() && !libs.IsNull()) {
    if (!libs.IsSequence()) {
      v.error(libs, "plugins",
              fmt::format("expected a list of library paths, got {}", node_type(libs)));
    } else {
      // A relative name is looked for beside the scenario file, then in the
      // working directory, and loaded by its absolute path: the system's
      // library search never applies.
      namespace fs = std::filesystem;
      std::error_code ec;
      const bool from_file = fs::is_regular_file(source, ec);
      const fs::path base = from_file ? fs::absolute(source, ec).parent_path() : fs::path();
      for (std::size_t k = 0; k < libs.size(); ++k) {
        const std::string kpath = fmt::format("plugins[{}]", k);
        if (!libs[k].IsScalar() || libs[k].Scalar().empty()) {
          v.error(libs[k], kpath,
                  fmt::format("expected a library path, got {}",
                              libs[k].IsScalar() ? "an empty string" : node_type(libs[k])));
          continue;
        }
        const fs::path name = libs[k].Scalar();
        std::vector<std::string> tried;
        if (name.is_relative() && from_file)
          tried.push_back((base / name).lexically_normal().string());
        if (const auto p = fs::absolute(name, ec).lexically_normal().string();
            std::find(tried.begin(), tried.end(), p) == tried.end())
          tried.push_back(p);
        const auto lib = std::find_if(tried.begin(), tried.end(),
                                      [&](const std::string& p) { return fs::exists(p, ec); });
        if (lib == tried.end()) {
          v.error(libs[k], kpath,
                  fmt::format("plug-in library '{}' could not be loaded: no such file (looked for "
                              "{})",
                              name.string(), join(tried)));
          continue;
        }
        try {
          Registry::global().load_library(*lib);
          sc.plugin_libraries.push_back(*lib);
        } catch (const Error& e) {
          v.error(libs[k], kpath, e.what());
        }
      }
      // Absolute, so that the resolved scenario finds them from anywhere.
      for (const auto& lib : sc.plugin_libraries) res["plugins"].push_back(lib);
    }
  }

  if (const YAML::Node n = root["scenario"]; !n.IsDefined())
    v.error(root, "scenario", "missing required key 'scenario' (the scenario's name)");
  else if (!n.IsScalar())
    v.error(place(root, "scenario"), "scenario",
            fmt::format("expected a name, got {}", node_type(n)));
  else if (const std::string why = name_problem(n.Scalar()); !why.empty())
    v.error(place(root, "scenario"), "scenario",
            fmt::format("{} (a name is one path component: the default output directory is "
                        "out/<name>)",
                        why));
  else
    sc.name = n.Scalar();
  res["scenario"] = sc.name;

  if (const YAML::Node n = root["seed"]; n.IsDefined()) {
    const std::string text = n.IsScalar() ? n.Scalar() : "";
    std::uint64_t s = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
      v.error(place(root, "seed"), "seed",
              fmt::format("expected a non-negative integer below 2^64 (the random seed), got {}",
                          n.IsScalar() ? "'" + text + "'" : node_type(n)));
    else
      sc.seed = s;
  }
  res["seed"] = sc.seed;

  res["material"] = YAML::Node(YAML::NodeType::Map);
  res["fluid"] = YAML::Node(YAML::NodeType::Map);
  sc.material = v.section(root["material"], "material", Medium::material_schema(), res["material"]);
  sc.fluid = v.section(root["fluid"], "fluid", Medium::fluid_schema(), res["fluid"]);

  if (const YAML::Node d = root["domain"]; !d.IsDefined()) {
    v.error(root, "domain", "missing required section 'domain' (with a 'kind')");
  } else if (const PluginInfo* info =
                 v.kind(d, place(root, "domain"), "domain", PluginKind::domain)) {
    sc.domain_kind = info->name;
    res["domain"] = YAML::Node(YAML::NodeType::Map);
    res["domain"]["kind"] = info->name;
    sc.domain = v.section(d, "domain", info->schema, res["domain"], {"kind"});
  }

  std::vector<YAML::Node> interaction_keys;  // parallel to sc.interactions
  if (const YAML::Node in = root["interactions"]; !in.IsDefined()) {
    v.error(root, "interactions",
            "missing required section 'interactions' (the force plug-ins; {} for none)");
  } else if (!in.IsNull() && !in.IsMap()) {
    v.error(in, "interactions",
            fmt::format("expected a mapping of plug-in names, got {}", node_type(in)));
  } else {
    res["interactions"] = YAML::Node(YAML::NodeType::Map);
    std::map<PluginKind, int> taken;  // plug-ins of the kinds a scene takes one of
    std::map<std::string, YAML::Mark> seen;
    if (in.IsMap())
      for (const auto& kv : in) {
        const auto key = v.key(kv.first, "interactions", seen);
        if (!key) continue;
        const std::string& name = *key;
        const std::string path = "interactions." + name;
        const PluginInfo* info = Registry::global().find(name);
        if (info && !is_interaction(info->kind)) {
          v.error(kv.first, path,
                  fmt::format("'{}' is not an interaction but a plug-in of kind {}; name it as "
                              "{}.kind instead",
                              name, kind_name(info->kind), kind_info(info->kind).section));
          continue;
        }
        if (!info) {
          std::vector<std::string> known;
          for (const PluginInfo* p : Registry::global().all())
            if (is_interaction(p->kind)) known.push_back(p->name);
          v.error(
              kv.first, path,
              fmt::format("unknown interaction plug-in '{}'; registered: {} (out-of-tree plug-ins "
                          "register when their library is listed under 'plugins')",
                          name, join(known)));
          continue;
        }
        if (kind_info(info->kind).count == KindCount::one && ++taken[info->kind] > 1)
          v.error(kv.first, path, fmt::format("a scene takes one {}", kind_info(info->kind).noun));
        res["interactions"][name] = YAML::Node(YAML::NodeType::Map);
        sc.interactions.emplace_back(name, v.section(kv.second, path, info->schema,
                                                     res["interactions"][name], {}, kv.first));
        interaction_keys.push_back(kv.first);
      }
    for (std::size_t k = 0; k < sc.interactions.size(); ++k) {
      const std::string& name = sc.interactions[k].first;
      for (const auto& need : Registry::global().find(name)->requires_plugins)
        if (!sc.has_interaction(need))
          v.error(interaction_keys[k], "interactions." + name,
                  fmt::format("'{}' acts in contact and needs '{}' in the same scene", name, need));
    }
  }

  if (const YAML::Node it = root["integrator"]; !it.IsDefined()) {
    const std::string kind = *integrator_section_schema().find_string("kind")->default_value;
    sc.integrator_kind = kind;
    sc.integrator = Params::defaults(Registry::global().find(kind)->schema);
    res["integrator"]["kind"] = kind;
    for (const auto& [k, x] : sc.integrator.values()) res["integrator"][k] = x;
  } else if (const PluginInfo* info =
                 v.kind(it, place(root, "integrator"), "integrator", PluginKind::integrator)) {
    sc.integrator_kind = info->name;
    res["integrator"] = YAML::Node(YAML::NodeType::Map);
    res["integrator"]["kind"] = info->name;
    sc.integrator = v.section(it, "integrator", info->schema, res["integrator"], {"kind"});
  }

  res["run"] = YAML::Node(YAML::NodeType::Map);
  const std::set<std::string> run_own = {"strain_end", "sample_strain", "stop"};
  sc.run = v.section(root["run"], "run", run_schema(), res["run"], run_own);
  const YAML::Node run_node = root["run"];
  auto run_key = [&](const char* key) {
    return run_node.IsMap() ? static_cast<const YAML::Node&>(run_node)[key] : YAML::Node();
  };
  // The keys in strain units, given in place of keys of run_schema(), have a
  // schema of their own (they have no default).
  for (const ParamSpec& spec : run_strain_schema().params) {
    const YAML::Node n = run_node.IsMap() ? run_key(spec.name.c_str()) : YAML::Node();
    if (!run_node.IsMap() || !n.IsDefined()) continue;
    const std::string path = "run." + spec.name;
    double x = 0;
    if (!n.IsScalar()) {
      v.error(place(run_node, spec.name), path,
              fmt::format("expected a number (dimensionless), got {}", node_type(n)));
      continue;
    }
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      v.error(n, path, fmt::format("expected a number (dimensionless), got '{}'", n.Scalar()));
      continue;
    }
    if (!spec.in_range(x)) {
      v.error(n, path,
              fmt::format("{} is out of range: expected a value in {} ({})", n.Scalar(),
                          spec.range_text(), spec.doc));
      continue;
    }
    sc.run.set(spec.name, x);
    res["run"][spec.name] = x;
  }
  // (run_key gives a defined null node where `run` is not a mapping.)
  const YAML::Node stop_node = run_key("stop");
  if (run_node.IsMap() && stop_node.IsDefined()) {
    res["run"]["stop"] = YAML::Node(YAML::NodeType::Map);
    sc.run_stop = v.section(stop_node, "run.stop", run_stop_schema(), res["run"]["stop"]);
    auto given = [&](const char* key) {
      return stop_node.IsMap() && static_cast<const YAML::Node&>(stop_node)[key].IsDefined();
    };
    if ((stop_node.IsNull() || stop_node.IsMap()) && !given("plateau_window") &&
        !given("plateau_strain"))
      v.error(place(run_node, "stop"), "run.stop",
              "missing plateau_window (s) or plateau_strain (G t): the window over which n_p "
              "must have levelled off");
  }
  // Keys in strain units (G t) are converted into the keys in seconds they are
  // given in place of once the domain, and so its shear rate G, is built. The
  // resolved scenario states both; a file may give both only as it writes them
  // (the time equal to strain / G).
  struct StrainKey {
    std::string section;  // "run" or "run.stop"
    const char* strain;
    const char* time;
  };
  std::vector<StrainKey> strain_keys;
  for (const auto& [strain, time] :
       {std::pair{"strain_end", "t_end"}, std::pair{"sample_strain", "sample_dt"}})
    if (sc.run.has(strain)) strain_keys.push_back({"run", strain, time});
  if (sc.run_stop && sc.run_stop->has("plateau_strain"))
    strain_keys.push_back({"run.stop", "plateau_strain", "plateau_window"});
  auto key_node = [&](const std::string& section, const char* key) {
    const YAML::Node sec = section == "run" ? run_node : stop_node;
    return sec.IsMap() ? static_cast<const YAML::Node&>(sec)[key] : YAML::Node();
  };
  auto key_given = [&](const std::string& section, const char* key) {
    const YAML::Node sec = section == "run" ? run_node : stop_node;
    return sec.IsMap() && static_cast<const YAML::Node&>(sec)[key].IsDefined();
  };
  auto convert_strain = [&](const Domain& domain) {
    const double G = domain.shear_rate();
    for (const auto& k : strain_keys) {
      Params& p = k.section == "run" ? sc.run : *sc.run_stop;
      YAML::Node r = k.section == "run" ? res["run"] : res["run"]["stop"];
      const std::string spath = k.section + "." + k.strain, tpath = k.section + "." + k.time;
      const YAML::Node at = key_node(k.section, k.strain);
      if (!(G > 0 && std::isfinite(G))) {
        v.error(at, spath,
                fmt::format("strain units need a sheared domain, but domain '{}' "
                            "has shear rate G = {:g} s^-1; give {} in seconds instead",
                            sc.domain_kind, G, tpath));
        continue;
      }
      const double t = p[k.strain] / G;
      if (key_given(k.section, k.time) && !(p[k.time] == t)) {
        v.error(at, spath,
                fmt::format("give {} or {}, not both ({} = {:.9g} s is not {} / G = {:.9g} s; "
                            "both may be given only as a resolved scenario states them, equal)",
                            tpath, spath, tpath, p[k.time], spath, t));
        continue;
      }
      p.set(k.time, t);
      r[k.time] = t;
    }
  };
  // The limits on the run's length, on t_end and sample_dt in seconds (derived
  // from strain units when the file gives those: `derived` says so).
  auto check_run_length = [&](const std::string& derived) {
    auto given = [&](const char* time, const char* strain) {
      return sc.run.has(strain) ? std::pair{run_key(strain), fmt::format("run.{}", strain)}
                                : std::pair{run_key(time), fmt::format("run.{}", time)};
    };
    if (sc.run.has("t_end") && sc.run.has("sample_dt")) {
      const double t_end = sc.run["t_end"], dt = sc.run["sample_dt"];
      const double samples = t_end / dt;
      const auto [at, path] = given("sample_dt", "sample_strain");
      if (dt > t_end)
        v.error(at, path,
                fmt::format("{:g} s exceeds run.t_end = {:g} s: the run would take no sample{}", dt,
                            t_end, derived));
      else if (!(samples <= kMaxSamples))
        v.error(at, path,
                fmt::format("run.t_end / run.sample_dt = {:g} / {:g} = {:.3g} samples, more than "
                            "the {:g} a run may take (every sample is kept for the analysis){}",
                            t_end, dt, samples, kMaxSamples, derived));
    }
    // A fixed step (dt), or the largest step of an adaptive one (dt_max), sets
    // the fewest steps the run takes.
    if (sc.run.has("t_end"))
      for (const char* key : {"dt", "dt_max"})
        if (sc.integrator.has(key) && !(sc.run["t_end"] / sc.integrator[key] <= kMaxSteps)) {
          const YAML::Node it = root["integrator"];
          v.error(it.IsMap() ? static_cast<const YAML::Node&>(it)[key] : YAML::Node(),
                  fmt::format("integrator.{}", key),
                  fmt::format("run.t_end / integrator.{} = {:g} / {:g} = {:.3g} steps, more than "
                              "the {:g} a run may take (it would not end in weeks){}",
                              key, sc.run["t_end"], sc.integrator[key],
                              sc.run["t_end"] / sc.integrator[key], kMaxSteps, derived));
        }
    // The stop's window must hold two samples and fit in the run.
    if (sc.run_stop && sc.run_stop->has("plateau_window") && sc.run.has("t_end") &&
        sc.run.has("sample_dt")) {
      const double w = (*sc.run_stop)["plateau_window"];
      const bool strain = sc.run_stop->has("plateau_strain");
      const char* key = strain ? "plateau_strain" : "plateau_window";
      const YAML::Node at = key_node("run.stop", key);
      if (w < sc.run["sample_dt"])
        v.error(at, fmt::format("run.stop.{}", key),
                fmt::format("a window of {:g} s is shorter than run.sample_dt = {:g} s: it would "
                            "hold one sample{}",
                            w, static_cast<double>(sc.run["sample_dt"]), derived));
      else if (w > sc.run["t_end"])
        v.error(at, fmt::format("run.stop.{}", key),
                fmt::format("a window of {:g} s exceeds run.t_end = {:g} s: the stop could never "
                            "fire{}",
                            w, static_cast<double>(sc.run["t_end"]), derived));
    }
  };
  if (strain_keys.empty()) check_run_length("");

  res["analysis"] = YAML::Node(YAML::NodeType::Map);
  sc.analysis = v.section(root["analysis"], "analysis", analysis_schema(), res["analysis"]);
  if (sc.analysis.has("growth_lo") && sc.analysis.has("growth_hi") &&
      !(sc.analysis["growth_lo"] < sc.analysis["growth_hi"]))
    v.error(static_cast<const YAML::Node&>(root["analysis"])["growth_hi"], "analysis.growth_hi",
            fmt::format("{:g} must exceed growth_lo = {:g}", sc.analysis["growth_hi"],
                        sc.analysis["growth_lo"]));

  res["numerics"] = YAML::Node(YAML::NodeType::Map);
  sc.numerics = v.section(root["numerics"], "numerics", numerics_schema(), res["numerics"]);

  parse_initial(v, root, source, sc, res);

  // Composing builds every plug-in, so that the checks their constructors make
  // are reported at the place that configures each.
  if (v.errors().empty()) {
    sc.medium = Medium::from(sc.material, sc.fluid);
    const Composition parts =
        compose(sc, [&](const std::string& path, std::size_t k, const std::exception& e) {
          v.error(k < interaction_keys.size() ? interaction_keys[k] : root[path], path, e.what());
        });
    if (!strain_keys.empty() && parts.domain) {
      convert_strain(*parts.domain);
      if (v.errors().empty())
        check_run_length(
            fmt::format(" (from strain units at G = {:g} s^-1)", parts.domain->shear_rate()));
    }
  }

  if (!v.errors().empty()) {
    std::string msg = fmt::format("{}: the scenario is not valid ({} problem{}):", source,
                                  v.errors().size(), v.errors().size() == 1 ? "" : "s");
    for (const auto& e : v.errors()) msg += "\n  " + e;
    throw Error(msg);
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << res;
  sc.resolved_yaml = out.c_str();
  return sc;
}

}  // namespace coagulum
