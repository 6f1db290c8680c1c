#include "io/run_summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <span>
#include <sstream>
#include <variant>

#include "core/error.hpp"
#include "core/atomic_file.hpp"

namespace granlab::io {

namespace {

using Json = nlohmann::ordered_json;  // keeps the keys in the order they are set

// One key of an object and the struct member it holds. Writing and reading both go through
// the one list of each struct (fields_of), so they cannot disagree on a name or on the order.
template <class S>
using Member = std::variant<std::string S::*, std::optional<std::string> S::*, double S::*,
                            bool S::*, std::optional<bool> S::*, std::int64_t S::*,
                            std::optional<std::int64_t> S::*, std::uint64_t S::*,
                            std::vector<double> S::*, std::vector<StageSummary> S::*,
                            std::optional<UniformitySummary> S::*>;

template <class S>
struct Field {
  const char* key;
  Member<S> member;
  bool sheared_only = false;  // RunSummary: written only for a sheared run
};

template <class S>
std::span<const Field<S>> fields_of();

template <>
std::span<const Field<StageSummary>> fields_of<StageSummary>() {
  using S = StageSummary;
  static const Field<S> f[] = {
      {"steps", &S::steps},
      {"wall_clock_s", &S::wall_clock_s},
      {"converged", &S::converged},
      {"ended", &S::ended},
      {"criteria", &S::criteria},
      {"compaction_steps", &S::compaction_steps},
      {"compaction_ended", &S::compaction_ended},
      {"detail", &S::detail},
  };
  return f;
}

template <>
std::span<const Field<UniformitySummary>> fields_of<UniformitySummary>() {
  using S = UniformitySummary;
  static const Field<S> f[] = {
      {"radius_m", &S::radius_m},
      {"particles_per_sphere", &S::particles_per_sphere},
      {"void_ratios", &S::void_ratios},
      {"mean_void_ratio", &S::mean_void_ratio},
      {"max_relative_deviation", &S::max_relative_deviation},
      {"pass", &S::pass},
  };
  return f;
}

template <>
std::span<const Field<RunSummary>> fields_of<RunSummary>() {
  using S = RunSummary;
  constexpr bool shear = true;
  static const Field<S> f[] = {
      {"title", &S::title},
      {"test", &S::test},
      {"sample", &S::sample},
      {"e_ini_target", &S::e_ini_target},
      {"beta", &S::beta},
      {"zeta_c", &S::zeta_c},
      {"mu", &S::mu},
      {"rolling", &S::rolling},
      {"twisting", &S::twisting},
      {"equal_stiffness", &S::equal_stiffness},
      {"sigma3", &S::sigma3},
      {"strain_rate", &S::strain_rate},
      {"seed", &S::seed},
      {"stopped_after", &S::stopped_after},
      {"n_particles", &S::n_particles},
      {"e_before_shear", &S::e_before_shear, shear},
      {"e_before_shear_deviation", &S::e_before_shear_deviation, shear},
      {"p_before_shear", &S::p_before_shear, shear},
      {"peak_phi_deg", &S::peak_phi_deg, shear},
      {"strain_at_peak", &S::strain_at_peak, shear},
      {"residual_phi_deg", &S::residual_phi_deg, shear},
      {"q_peak", &S::q_peak, shear},
      {"q_cs", &S::q_cs, shear},
      {"p_cs", &S::p_cs, shear},
      {"e_cs", &S::e_cs, shear},
      {"CN_cs", &S::CN_cs, shear},
      {"share_D_s", &S::share_D_s, shear},
      {"share_D_r", &S::share_D_r, shear},
      {"share_D_t", &S::share_D_t, shear},
      {"share_D_damp", &S::share_D_damp, shear},
      {"share_D_visc", &S::share_D_visc, shear},
      {"share_elastic", &S::share_elastic, shear},
      {"max_balance_error", &S::max_balance_error, shear},
      {"max_servo_error", &S::max_servo_error, shear},
      {"inertial_number_min", &S::inertial_number_min, shear},
      {"inertial_number_max", &S::inertial_number_max, shear},
      {"wall_clock_s", &S::wall_clock_s, shear},
      {"steps", &S::steps},
      {"stages", &S::stages},
      {"uniformity", &S::uniformity},
      {"warnings", &S::warnings},
  };
  return f;
}

// --- writing -----------------------------------------------------------------------------

template <class S>
Json object_of(const S& s, bool sheared = true);

Json encode(const std::string& v) { return v; }
Json encode(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json encode(bool v) { return v; }
Json encode(std::int64_t v) { return v; }
Json encode(std::uint64_t v) { return v; }
Json encode(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(encode(x));
  return a;
}
Json encode(const UniformitySummary& v) { return object_of(v); }
Json encode(const std::vector<StageSummary>& v) {
  Json o = Json::object();
  for (const auto& stage : v) o[stage.name] = object_of(stage);  // a repeated name: replaced
  return o;
}

template <class T>
void put(Json& j, const char* key, const T& v) {
  j[key] = encode(v);
}
template <class T>
void put(Json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = encode(*v);
}

template <class S>
Json object_of(const S& s, bool sheared) {
  Json j = Json::object();
  for (const auto& f : fields_of<S>())
    if (sheared || !f.sheared_only) std::visit([&](auto m) { put(j, f.key, s.*m); }, f.member);
  return j;
}

// --- reading -----------------------------------------------------------------------------

// Where a value is: the file and the dotted key, for messages.
struct Where {
  const std::string& source;
  std::string key;

  Where operator/(const std::string& sub) const { return Where{source, key + "." + sub}; }
  [[noreturn]] void fail(const Json& v, const char* expected) const {
    std::string text = v.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    throw Error(fmt::format("{}: key '{}' = {}: expected {}", source, key, text, expected));
  }
};

template <class S>
void read_object(const Json& j, S& s, const Where& at);

void take(const Json& v, std::string& out, const Where& at) {
  if (!v.is_string()) at.fail(v, "a string");
  out = v.get<std::string>();
}
void take(const Json& v, double& out, const Where& at) {
  if (v.is_null())
    out = kNaN;
  else if (v.is_number())
    out = v.get<double>();
  else
    at.fail(v, "a number or null");
}
void take(const Json& v, bool& out, const Where& at) {
  if (!v.is_boolean()) at.fail(v, "true or false");
  out = v.get<bool>();
}
void take(const Json& v, std::int64_t& out, const Where& at) {
  if (!v.is_number_integer() ||
      (v.is_number_unsigned() && !std::in_range<std::int64_t>(v.get<std::uint64_t>())))
    at.fail(v, "an integer");
  out = v.get<std::int64_t>();
}
void take(const Json& v, std::uint64_t& out, const Where& at) {
  if (!v.is_number_unsigned()) at.fail(v, "a non-negative integer");
  out = v.get<std::uint64_t>();
}
void take(const Json& v, std::vector<double>& out, const Where& at) {
  if (!v.is_array()) at.fail(v, "a list of numbers");
  out.clear();
  for (std::size_t k = 0; k < v.size(); ++k) {
    double x = kNaN;
    take(v[k], x, at / std::to_string(k));
    out.push_back(x);
  }
}
void take(const Json& v, UniformitySummary& out, const Where& at) { read_object(v, out, at); }
void take(const Json& v, std::vector<StageSummary>& out, const Where& at) {
  if (!v.is_object()) at.fail(v, "an object of stages");
  out.clear();
  for (const auto& [name, stage] : v.items()) {
    StageSummary s;
    s.name = name;
    read_object(stage, s, at / name);
    out.push_back(std::move(s));
  }
}
template <class T>
void take(const Json& v, std::optional<T>& out, const Where& at) {
  if (v.is_null()) {
    out.reset();
    return;
  }
  T value{};
  take(v, value, at);
  out = std::move(value);
}

template <class S>
void read_object(const Json& j, S& s, const Where& at) {
  if (!j.is_object()) at.fail(j, "an object");
  for (const auto& f : fields_of<S>()) {
    const auto it = j.find(f.key);
    if (it == j.end()) continue;  // absent: the field keeps its default
    std::visit([&](auto m) { take(*it, s.*m, at.key.empty() ? Where{at.source, f.key} : at / f.key); },
               f.member);
  }
}

}  // namespace

std::string run_summary_json(const RunSummary& summary) {
  // Invalid UTF-8 in a string (none is expected: the config is UTF-8) is replaced, not fatal.
  return object_of(summary, summary.sheared()).dump(2, ' ', false, Json::error_handler_t::replace) +
         "\n";
}

void write_run_summary(const std::string& path, const RunSummary& summary) {
  write_file_atomic(path, run_summary_json(summary));
}

RunSummary parse_run_summary(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw Error(fmt::format("{}: not valid JSON: {}", source, e.what()));
  }
  if (!j.is_object()) throw Error(fmt::format("{}: the summary must be one JSON object", source));
  RunSummary s;
  read_object(j, s, Where{source, ""});
  return s;
}

RunSummary read_run_summary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the file", path));
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(fmt::format("{}: cannot read the file", path));
  return parse_run_summary(text.str(), path);
}

}  // namespace granlab::io
