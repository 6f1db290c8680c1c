#include "runs/campaign.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <fmt/format.h>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/input_file.hpp"
#include "io/toml_section.hpp"
#include "lab/preparation.hpp"

namespace granlab::runs {

using namespace granlab::lab;  // the lab's configs, sessions and stages

namespace fs = std::filesystem;

namespace {

// A value to set: dotted config key and the TOML node (owned by a one-element array).
struct Setting {
  std::string key;
  toml::array value;  // exactly one element
  const toml::node& node() const { return *value.get(0); }
};

std::string literal(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return fmt::format("{}", f->get());  // shortest
  std::ostringstream s;
  s << toml::toml_formatter(n, toml::format_flags::none);
  return s.str();
}

Setting make_setting(const std::string& key, const toml::node& n) {
  Setting s{key, {}};
  n.visit([&](auto&& v) { s.value.push_back(v); });
  return s;
}

// Leaves of a (nested) table as dotted keys: `model.beta = 1` and `"model.beta" = 1` alike.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, &v);
  }
}

// Apply a dotted key to a config table, creating the tables on the way.
void apply(toml::table& root, const Setting& s, const std::string& where) {
  toml::table* t = &root;
  std::string_view rest = s.key;
  for (;;) {
    const auto dot = rest.find('.');
    const std::string part(rest.substr(0, dot));
    if (part.empty())
      throw Error(fmt::format("{}: key '{}' has an empty part; write dotted config keys such as "
                              "\"model.beta\"", where, s.key));
    if (dot == std::string_view::npos) {
      s.node().visit([&](auto&& v) { t->insert_or_assign(part, v); });
      return;
    }
    auto* node = t->get(part);
    if (node == nullptr) {
      t->insert_or_assign(part, toml::table{});
      node = t->get(part);
    }
    if (!node->is_table())
      throw Error(fmt::format("{}: key '{}': '{}' is a value, not a table", where, s.key, part));
    t = node->as_table();
    rest = rest.substr(dot + 1);
  }
}

// The order of the labels in a run name: the usual study axes first, then alphabetical.
int label_rank(const std::string& key) {
  static const std::vector<std::string> order{
      "shear.test",       "preparation.sample", "model.beta",         "model.zeta_c",
      "model.mu",         "model.rolling",      "model.twisting",     "model.equal_stiffness",
      "isotropic.sigma3", "shear.strain_rate",  "shear.final_strain", "assembly.n_particles",
      "seed"};
  const auto it = std::find(order.begin(), order.end(), key);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

bool label_less(const std::string& a, const std::string& b) {
  const int ra = label_rank(a), rb = label_rank(b);
  return ra != rb ? ra < rb : a < b;
}

std::string number_text(const toml::node& n) {
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return fmt::format("{:g}", f->get());
  return "";
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '+';
    out += ok ? c : '-';
  }
  return out;
}

// One matrix axis: the key and its values.
struct Axis {
  std::string key;
  std::vector<Setting> values;
};

std::vector<Axis> read_matrix(const toml::table& m, const std::string& where) {
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  flatten(m, "", leaves);
  std::vector<Axis> axes;
  for (const auto& [key, node] : leaves) {
    const auto* list = node->as_array();
    if (list == nullptr || list->empty())
      throw Error(fmt::format("{}: matrix key '{}' = {}: give a non-empty list of values, e.g. "
                              "\"model.beta\" = [0, 0.1, 0.2]",
                              where, key, literal(*node)));
    Axis a{key, {}};
    for (const auto& v : *list) a.values.push_back(make_setting(key, v));
    axes.push_back(std::move(a));
  }
  std::sort(axes.begin(), axes.end(), [](const Axis& x, const Axis& y) { return label_less(x.key, y.key); });
  return axes;
}

// Cartesian product of the axes (no axes: one empty combination).
std::vector<std::vector<const Setting*>> product(const std::vector<Axis>& axes) {
  std::vector<std::vector<const Setting*>> out{{}};
  for (const auto& a : axes) {
    std::vector<std::vector<const Setting*>> next;
    for (const auto& combo : out)
      for (const auto& v : a.values) {
        auto c = combo;
        c.push_back(&v);
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  return out;
}

void check_keys(const toml::table& t, const std::set<std::string>& allowed, const std::string& where) {
  for (const auto& [k, v] : t) {
    if (allowed.count(std::string(k.str())) != 0) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw Error(fmt::format("{}: unknown campaign key '{}' (allowed here: {})", where, k.str(), list));
  }
}

// Deep merge: `over` wins.
void merge(toml::table& into, const toml::table& over) {
  for (const auto& [k, v] : over) {
    auto* mine = into.get(k);
    if (mine != nullptr && mine->is_table() && v.is_table())
      merge(*mine->as_table(), *v.as_table());
    else
      // (the binding is captured through a reference of its own: clang before 16 cannot)
      v.visit([&into, &key = k](auto&& x) { into.insert_or_assign(key, x); });
  }
}

// The most runs a campaign may have (the paper's study has 47).
constexpr std::size_t kMaxRuns = 1000;

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

// Two runs with the same resolved config (and the same starting state) are one test run twice:
// both would enter every fit, the report and the trend checks. Refused, naming both.
void refuse_repeated_runs(const CampaignSpec& spec) {
  std::map<std::string, const CampaignRun*> seen;
  for (const auto& r : spec.runs) {
    const std::string identity = r.lab.resolved.to_toml("") + "\nfrom_state = " + r.from_state;
    const auto [it, fresh] = seen.emplace(identity, &r);
    if (!fresh)
      throw Error(fmt::format("{}: runs '{}' and '{}' have the same config, so one test would run "
                              "twice and count twice in the fits and the report; remove one of "
                              "them or make them differ in a key",
                              spec.file, it->second->name, r.name));
  }
}

}  // namespace

std::string run_name_label(const std::string& key, const toml::node& v) {
  static const std::map<std::string, std::string> shorts{
      {"model.beta", "beta"},         {"model.zeta_c", "zc"},         {"model.mu", "mu"},
      {"model.rolling", "roll"},      {"model.twisting", "twist"},    {"model.equal_stiffness", "eqk"},
      {"isotropic.sigma3", "s"},      {"shear.strain_rate", "rate"},  {"shear.final_strain", "eps"},
      {"assembly.n_particles", "n"},  {"preparation.mu", "pmu"},      {"seed", "seed"}};
  const auto it = shorts.find(key);
  const std::string tail = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
  const std::string name = it != shorts.end() ? it->second : tail;
  if (const auto* s = v.as_string()) return sanitize(s->get());
  if (const auto* b = v.as_boolean()) return b->get() ? name : "no" + name;
  if (v.is_number()) {
    if (key == "isotropic.sigma3")  // [Pa] -> "s100k"
      return fmt::format("s{:g}k", v.value<double>().value_or(0.0) / 1e3);
    return sanitize(name + number_text(v));
  }
  if (const auto* a = v.as_array()) {
    std::string s = name;
    for (const auto& x : *a) s += (s == name ? "" : "-") + number_text(x);
    return sanitize(s);
  }
  return sanitize(name);
}

std::string preparation_text(const LabConfig& cfg) {
  return lab::preparation_text(lab::preparation_inputs(cfg));
}

std::string preparation_key(const LabConfig& cfg) {
  const PreparationInputs in = lab::preparation_inputs(cfg);
  return sanitize(fmt::format("{}_n{}_seed{}_{}", in.preparation.sample, in.assembly.n_particles,
                              in.seed, fnv1a_hex(lab::preparation_text(in)).substr(0, 10)));
}

CampaignSpec read_campaign_text(const std::string& text, const std::string& file,
                                const std::string& base_dir) {
  const toml::table root = io::parse_toml_string(text, file);
  check_keys(root, {"base", "campaign", "matrix", "variant"}, file);
  CampaignSpec spec;
  spec.file = file;

  // [campaign]
  {
    io::TomlSection c(root, "", file);
    io::TomlSection t = c.table("campaign");
    spec.name = t.string("name", fs::path(file).stem().string());
    spec.jobs = t.integer("jobs", 2, 1, 256);
    spec.threads_per_job = t.integer("threads_per_job", 1, 1, 1024);
    t.finish();
    if (sanitize(spec.name) != spec.name || spec.name.empty())
      t.fail("name", fmt::format("= \"{}\": use letters, digits, '.', '_', '-' or '+'", spec.name));
  }

  // base = "file.toml", or an inline [base] table of config keys, optionally with
  // file = "test.toml" whose keys it overrides (TOML allows only one `base` key).
  toml::table base;
  if (const auto* b = root.get("base")) {
    if (const auto* path = b->as_string()) {
      base = io::parse_toml_file((fs::path(base_dir) / path->get()).string());
    } else if (const auto* t = b->as_table()) {
      toml::table inline_keys = *t;
      if (const auto* f = inline_keys.get("file")) {
        if (!f->is_string())
          throw Error(fmt::format("{}: base.file = {}: give a config file name", file, literal(*f)));
        base = io::parse_toml_file((fs::path(base_dir) / f->as_string()->get()).string());
        inline_keys.erase("file");
      }
      merge(base, inline_keys);
    } else {
      throw Error(fmt::format("{}: base = {}: give a file name (base = \"test.toml\") or a [base] "
                              "table of config keys", file, literal(*b)));
    }
  }

  // Expand: the main matrix, then each variant.
  struct Pending {
    std::string name, variant, from_state;
    std::vector<const Setting*> settings;
  };
  std::vector<Pending> pending;
  std::vector<std::vector<Axis>> axes_store;   // keeps the Settings alive
  std::vector<std::vector<Setting>> set_store;
  axes_store.reserve(1024);
  set_store.reserve(1024);
  auto add_combos = [&](const std::string& prefix, const std::string& variant,
                        const std::string& from_state, const std::vector<Setting>* sets) {
    // Counted before the product is made: a few keys with a few values each multiply to more
    // runs than could ever be run (8 keys x 8 values: 16.8 million), and than fit in memory.
    std::size_t combos = 1;
    for (const auto& a : axes_store.back()) combos = std::min(combos * a.values.size(), kMaxRuns + 1);
    if (pending.size() + combos > kMaxRuns)
      throw Error(fmt::format("{}: {} makes the campaign more than {} runs: vary fewer keys or "
                              "values, or split the study into several campaigns",
                              file, variant.empty() ? "[matrix]" : "variant '" + variant + "'",
                              kMaxRuns));
    for (const auto& combo : product(axes_store.back())) {
      Pending p{prefix, variant, from_state, {}};
      if (sets != nullptr)
        for (const auto& s : *sets) p.settings.push_back(&s);
      for (const Setting* s : combo) {
        p.settings.push_back(s);
        const std::string label = run_name_label(s->key, s->node());
        p.name += (p.name.empty() ? "" : "_") + label;
      }
      if (p.name.empty()) p.name = spec.name;
      pending.push_back(std::move(p));
    }
  };
  const toml::array* variants = nullptr;
  if (const auto* v = root.get("variant")) {
    variants = v->as_array();
    if (variants == nullptr || !variants->is_array_of_tables())
      throw Error(fmt::format("{}: variant must be a list of tables ([[variant]] entries)", file));
  }
  const auto* matrix = root.get("matrix");
  if (matrix != nullptr && !matrix->is_table())
    throw Error(fmt::format("{}: matrix must be a table ([matrix]) of dotted keys = lists", file));
  if (matrix != nullptr || variants == nullptr || variants->empty()) {
    axes_store.push_back(matrix ? read_matrix(*matrix->as_table(), file + " [matrix]") : std::vector<Axis>{});
    add_combos("", "", "", nullptr);
  }
  if (variants != nullptr) {
    std::size_t index = 0;
    for (const auto& node : *variants) {
      const auto& v = *node.as_table();
      const std::string where = fmt::format("{} [[variant]] #{}", file, ++index);
      check_keys(v, {"from_state", "matrix", "name", "set"}, where);
      const auto* name = v.get_as<std::string>("name");
      if (name == nullptr || name->get().empty())
        throw Error(fmt::format("{}: name is missing: give each variant a name = \"...\"", where));
      const std::string vname = name->get();
      if (sanitize(vname) != vname)
        throw Error(fmt::format("{}: name = \"{}\": use letters, digits, '.', '_', '-' or '+'", where, vname));
      set_store.emplace_back();
      if (const auto* s = v.get("set")) {
        if (!s->is_table())
          throw Error(fmt::format("{} ({}): set must be a table of config keys", where, vname));
        std::vector<std::pair<std::string, const toml::node*>> leaves;
        flatten(*s->as_table(), "", leaves);
        for (const auto& [k, n] : leaves) set_store.back().push_back(make_setting(k, *n));
      }
      std::string from;
      if (const auto* f = v.get("from_state")) {
        if (!f->is_string())
          throw Error(fmt::format("{} ({}): from_state must be a file name", where, vname));
        from = (fs::path(base_dir) / f->as_string()->get()).lexically_normal().string();
        if (!fs::exists(from))
          throw Error(fmt::format("{} ({}): from_state = \"{}\": no such file", where, vname, from));
      }
      const auto* m = v.get("matrix");
      if (m != nullptr && !m->is_table())
        throw Error(fmt::format("{} ({}): matrix must be a table of dotted keys = lists", where, vname));
      axes_store.push_back(m ? read_matrix(*m->as_table(), where + " matrix") : std::vector<Axis>{});
      const std::size_t first = pending.size();
      add_combos("", vname, from, &set_store.back());
      for (std::size_t k = first; k < pending.size(); ++k)
        pending[k].name = m ? vname + "_" + pending[k].name : vname;
    }
  }

  // Resolve every run; names must be unique.
  std::set<std::string> names, keys;
  for (const auto& p : pending) {
    if (!names.insert(p.name).second)
      throw Error(fmt::format("{}: two runs are named '{}'; give the variants distinct names or "
                              "vary distinct keys", file, p.name));
    const std::string where = fmt::format("{} run {}", file, p.name);
    toml::table cfg = base;
    CampaignRun r;
    r.name = p.name;
    r.variant = p.variant;
    r.from_state = p.from_state;
    for (const Setting* s : p.settings) {
      apply(cfg, *s, where);
      auto it = std::find_if(r.varied.begin(), r.varied.end(), [&](const auto& kv) { return kv.first == s->key; });
      if (it != r.varied.end())
        it->second = literal(s->node());
      else
        r.varied.emplace_back(s->key, literal(s->node()));
      keys.insert(s->key);
    }
    r.lab = read_lab_config(cfg, where);
    r.config_text = r.lab.resolved.to_toml(fmt::format("granlab campaign {}: run {}", spec.name, r.name));
    if (r.from_state.empty()) {
      r.prep_text = preparation_text(r.lab);
      r.prep_key = preparation_key(r.lab);
    }
    spec.runs.push_back(std::move(r));
  }
  refuse_repeated_runs(spec);
  spec.varied_keys.assign(keys.begin(), keys.end());
  std::sort(spec.varied_keys.begin(), spec.varied_keys.end(), label_less);
  return spec;
}

CampaignSpec read_campaign_file(const std::string& path) {
  const std::string text = io::read_input_file(path, "campaign", 16u << 20);
  const fs::path dir = fs::path(path).parent_path();
  return read_campaign_text(text, path, dir.empty() ? "." : dir.string());
}

std::string campaign_resolved_toml(const CampaignSpec& spec) {
  std::string out = fmt::format("# granlab campaign {} from {}: {} runs, jobs = {}, threads_per_job = {}\n",
                                spec.name, spec.file, spec.runs.size(), spec.jobs, spec.threads_per_job);
  out += "# Each run's full config is runs/<name>/config.toml.\n";
  for (const auto& r : spec.runs) {
    out += fmt::format("\n[[run]]\nname = \"{}\"\n", r.name);
    if (!r.variant.empty()) out += fmt::format("variant = \"{}\"\n", r.variant);
    if (!r.prep_key.empty()) out += fmt::format("preparation = \"{}\"\n", r.prep_key);
    if (!r.from_state.empty()) out += fmt::format("from_state = \"{}\"\n", r.from_state);
    for (const auto& [k, v] : r.varied) out += fmt::format("\"{}\" = {}\n", k, v);
  }
  return out;
}

}  // namespace granlab::runs
