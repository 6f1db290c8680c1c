// summary.json through io::RunSummary: the keys and their order (as docs/outputs.md lists
// them), the round trip of every field, null for what could not be computed, older folders
// with keys missing, errors naming the file and the key, and Python reading the file.

#include "io/run_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/shell_command.hpp"
#include "support/doc_tables.hpp"

namespace granlab::io {
namespace {

using granlab::testing::read_file;
using granlab::testing::scratch_dir;
using Json = nlohmann::ordered_json;

// A sheared run with every field set to a distinct value.
RunSummary full_summary() {
  RunSummary s;
  s.title = "CTC, dense, \"quoted\" \\ tab\t σ3";
  s.test = "ctc";
  s.sample = "dense";
  s.e_ini_target = 0.65;
  s.beta = 0.3;
  s.zeta_c = 2.1;
  s.mu = 0.5;
  s.rolling = true;
  s.twisting = false;
  s.equal_stiffness = false;
  s.sigma3 = 100e3;
  s.strain_rate = 1.0e-3 / 60;
  s.seed = std::uint64_t{1} << 62;
  s.n_particles = 10000;
  double v = 0.0;
  for (double* f : {&s.e_before_shear, &s.e_before_shear_deviation, &s.p_before_shear,
                    &s.peak_phi_deg, &s.strain_at_peak, &s.residual_phi_deg, &s.q_peak, &s.q_cs,
                    &s.p_cs, &s.e_cs, &s.CN_cs, &s.share_D_s, &s.share_D_r, &s.share_D_t,
                    &s.share_D_damp, &s.share_D_visc, &s.share_elastic, &s.max_balance_error,
                    &s.max_servo_error, &s.inertial_number_min, &s.inertial_number_max,
                    &s.wall_clock_s})
    *f = (v += 1.0) / 3.0;
  s.steps = 123456789012;
  StageSummary layer;
  layer.name = "layer1";
  layer.steps = 4000;
  layer.wall_clock_s = 1.5;
  layer.ended = "criteria";
  layer.criteria = "unbalanced-force ratio < 0.01";
  layer.compaction_steps = 2500;
  layer.compaction_ended = "target";
  layer.detail = "e = 0.7300 (target 0.7300)";
  StageSummary alternation;
  alternation.name = "alternation";
  alternation.ended = "at once";
  alternation.detail = "beta = 0.3";
  StageSummary shear;
  shear.name = "shear";
  shear.steps = 7;
  shear.converged = false;
  shear.wall_clock_s = 42.0;
  shear.detail = "ctc";
  s.stages = {layer, alternation, shear};
  UniformitySummary u;
  u.radius_m = 1.02e-3;
  u.particles_per_sphere = 690.5;
  u.void_ratios = {0.61, 0.63, std::nan("")};
  u.mean_void_ratio = 0.62;
  u.max_relative_deviation = 0.016;
  u.pass = true;
  s.uniformity = u;
  s.warnings = 2;
  return s;
}

std::vector<std::string> keys_of(const Json& j) {
  std::vector<std::string> k;
  for (const auto& [key, value] : j.items()) k.push_back(key);
  return k;
}

// The keys of each table under "## summary.json" in docs/outputs.md: the run, a stage, the
// uniformity check.
std::vector<std::vector<std::string>> documented_keys() {
  std::vector<std::vector<std::string>> out;
  for (const auto& table : granlab::testing::doc_tables(
           std::string(GRANLAB_SOURCE_DIR) + "/docs/outputs.md", "## summary.json")) {
    out.emplace_back();
    for (const auto& row : table) out.back().push_back(granlab::testing::unquoted(row.at(0)));
  }
  return out;
}

TEST(RunSummary, KeysInTheOrderDocsOutputsListsThem) {
  const Json j = Json::parse(run_summary_json(full_summary()));
  const auto docs = documented_keys();
  ASSERT_EQ(docs.size(), 3u) << "docs/outputs.md: a table of the run's keys, of a stage's and "
                                "of the uniformity check's under ## summary.json";
  std::vector<std::string> sheared = docs[0];
  std::erase(sheared, "stopped_after");  // only in a run stopped before shearing
  EXPECT_EQ(keys_of(j), sheared);
  EXPECT_EQ(keys_of(j["stages"]), (std::vector<std::string>{"layer1", "alternation", "shear"}));
  EXPECT_EQ(keys_of(j["stages"]["layer1"]), docs[1]);
  EXPECT_EQ(keys_of(j["stages"]["shear"]),
            (std::vector<std::string>{"steps", "wall_clock_s", "converged", "detail"}));
  EXPECT_EQ(keys_of(j["uniformity"]), docs[2]);
}

TEST(RunSummary, StoppedRunHasNoShearResults) {
  RunSummary s = full_summary();
  s.stopped_after = "vertical";
  s.uniformity.reset();
  const Json j = Json::parse(run_summary_json(s));
  EXPECT_EQ(keys_of(j), (std::vector<std::string>{
                            "title", "test", "sample", "e_ini_target", "beta", "zeta_c", "mu",
                            "rolling", "twisting", "equal_stiffness", "sigma3", "strain_rate",
                            "seed", "stopped_after", "n_particles", "steps", "stages",
                            "warnings"}));
  const RunSummary back = parse_run_summary(run_summary_json(s), "stopped.json");
  EXPECT_EQ(back.stopped_after, "vertical");
  EXPECT_FALSE(back.sheared());
  EXPECT_TRUE(std::isnan(back.peak_phi_deg));
  EXPECT_FALSE(back.uniformity.has_value());
}

TEST(RunSummary, EveryFieldRoundTripsExactly) {
  const RunSummary s = full_summary();
  const std::string text = run_summary_json(s);
  const RunSummary b = parse_run_summary(text, "full.json");
  EXPECT_EQ(run_summary_json(b), text);
  EXPECT_EQ(b.title, s.title);
  EXPECT_EQ(b.seed, s.seed);
  EXPECT_EQ(b.twisting, std::optional<bool>(false));
  EXPECT_EQ(b.strain_rate, s.strain_rate);  // exact: the shortest text that reads back
  EXPECT_EQ(b.wall_clock_s, s.wall_clock_s);
  EXPECT_EQ(b.steps, 123456789012);
  ASSERT_EQ(b.stages.size(), 3u);
  EXPECT_EQ(b.stages[0].compaction_steps, std::optional<std::int64_t>(2500));
  EXPECT_EQ(b.stages[2].name, "shear");
  EXPECT_FALSE(b.stages[2].converged);
  EXPECT_FALSE(b.stages[2].ended.has_value());
  ASSERT_TRUE(b.uniformity.has_value());
  ASSERT_EQ(b.uniformity->void_ratios.size(), 3u);
  EXPECT_TRUE(std::isnan(b.uniformity->void_ratios[2]));
}

TEST(RunSummary, NumbersAndNulls) {
  RunSummary s = full_summary();
  s.share_D_s = std::numeric_limits<double>::quiet_NaN();
  s.share_D_r = std::numeric_limits<double>::infinity();
  s.q_peak = 42.0;
  s.p_cs = 0.1;
  const std::string text = run_summary_json(s);
  EXPECT_NE(text.find("\n  \"share_D_s\": null,"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  \"share_D_r\": null,"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  \"q_peak\": 42.0,"), std::string::npos) << "a real stays a real";
  EXPECT_NE(text.find("\n  \"p_cs\": 0.1,"), std::string::npos) << "the shortest form";
  EXPECT_NE(text.find("\n  \"steps\": 123456789012,"), std::string::npos) << "integers exactly";
  EXPECT_NE(text.find("\n  \"seed\": 4611686018427387904,"), std::string::npos);
  EXPECT_NE(text.find(R"("title": "CTC, dense, \"quoted\" \\ tab\t σ3")"), std::string::npos)
      << "escaped, UTF-8 as it is";
  EXPECT_EQ(text.back(), '\n');
  const RunSummary b = parse_run_summary(text, "nulls.json");
  EXPECT_TRUE(std::isnan(b.share_D_s));
  EXPECT_TRUE(std::isnan(b.share_D_r));
}

TEST(RunSummary, OlderFoldersWithKeysMissingStillLoad) {
  const RunSummary b = parse_run_summary(
      R"({"test": "psc", "beta": 0.2, "n": 300, "rolling": false, "q_cs": null,
          "stages": {"shear": {"steps": 12, "detail": "a \"b\""}}, "future_key": [{"k": 1}]})",
      "old.json");
  EXPECT_EQ(b.test, "psc");
  EXPECT_DOUBLE_EQ(b.beta, 0.2);
  EXPECT_EQ(b.rolling, std::optional<bool>(false));
  EXPECT_FALSE(b.twisting.has_value());
  EXPECT_TRUE(b.sample.empty());
  EXPECT_TRUE(std::isnan(b.q_cs));
  EXPECT_TRUE(std::isnan(b.sigma3));
  EXPECT_TRUE(b.sheared());
  ASSERT_EQ(b.stages.size(), 1u);
  EXPECT_EQ(b.stages[0].steps, 12);
  EXPECT_EQ(b.stages[0].detail, "a \"b\"");
  EXPECT_FALSE(b.uniformity.has_value());
  EXPECT_DOUBLE_EQ(parse_run_summary(R"({"sigma3": 100000})", "int.json").sigma3, 1e5);
}

std::string error_of(const std::string& text) {
  try {
    parse_run_summary(text, "runs/a/summary.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(RunSummary, ErrorsNameTheFileAndTheKey) {
  const std::string bad = error_of(R"({"a": 1,})");
  EXPECT_NE(bad.find("runs/a/summary.json: not valid JSON"), std::string::npos) << bad;
  EXPECT_NE(error_of("[1]").find("runs/a/summary.json: the summary must be one JSON object"),
            std::string::npos);
  const std::string type = error_of(R"({"beta": "0.3"})");
  EXPECT_NE(type.find("runs/a/summary.json: key 'beta' = \"0.3\": expected a number"),
            std::string::npos) << type;
  const std::string nested = error_of(R"({"stages": {"shear": {"steps": 1.5}}})");
  EXPECT_NE(nested.find("key 'stages.shear.steps' = 1.5: expected an integer"),
            std::string::npos) << nested;
  const std::string list = error_of(R"({"uniformity": {"void_ratios": [0.6, "x"]}})");
  EXPECT_NE(list.find("key 'uniformity.void_ratios.1'"), std::string::npos) << list;
  EXPECT_NE(error_of(R"({"seed": -1})").find("key 'seed' = -1: expected a non-negative integer"),
            std::string::npos);
  try {
    read_run_summary("/nonexistent/summary.json");
    ADD_FAILURE() << "expected granlab::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/summary.json"), std::string::npos);
  }
}

TEST(RunSummary, WrittenAtomicallyAndReadInPython) {
  if (!std::filesystem::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  const auto dir = scratch_dir("io_summary_python");
  const std::string path = (dir / "summary.json").string();
  RunSummary s = full_summary();
  s.title = "tab\there \"q\" back\\slash \x01 σ";
  write_run_summary(path, s);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(read_run_summary(path).title, s.title);
  granlab::testing::write_file(dir / "check.py", R"PY(
import json, math, sys
d = json.load(open(sys.argv[1], encoding="utf-8"))
keys = list(d)
assert keys[:3] == ["title", "test", "sample"] and keys[-1] == "warnings", keys
assert d["title"] == "tab\there \"q\" back\\slash \x01 \u03c3", repr(d["title"])
assert d["seed"] == 2**62 and d["steps"] == 123456789012
assert d["uniformity"]["void_ratios"][2] is None and d["uniformity"]["pass"] is True
assert list(d["stages"]) == ["layer1", "alternation", "shear"]
print("ok")
)PY");
  const auto r = granlab::testing::run_command(
      "/usr/bin/python3 " + (dir / "check.py").string() + " " + path, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n") << r.err;
}

}  // namespace
}  // namespace granlab::io
