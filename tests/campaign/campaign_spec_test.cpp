// Campaign files: expansion of matrix x variants (names, count, resolved values), validation
// errors before any work, and the preparation key that decides which runs share a sample.

#include <algorithm>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <set>
#include <string>

#include "core/error.hpp"
#include "runs/campaign.hpp"
#include "support/run_granlab.hpp"

namespace gp = granlab::runs;

namespace {

const gp::CampaignRun& by_name(const gp::CampaignSpec& s, const std::string& name) {
  for (const auto& r : s.runs)
    if (r.name == name) return r;
  throw std::runtime_error("no run named " + name);
}

// The error message of reading `text` as a campaign ("" if it reads fine).
std::string error_of(const std::string& text) {
  try {
    gp::read_campaign_text(text, "c.toml", ".");
  } catch (const granlab::Error& e) {
    return e.what();
  }
  return "";
}

const char* study = R"(
[campaign]
name = "study"
jobs = 3
threads_per_job = 2
[base]
seed = 7
[base.assembly]
n_particles = 500
[matrix]
"shear.test" = ["ctc"]
"preparation.sample" = ["dense", "loose"]
"model.beta" = [0, 0.1, 0.2]
"isotropic.sigma3" = [50e3, 100e3, 200e3]
[[variant]]
name = "crush_a"
set = { "model.beta" = 0.30, "model.zeta_c" = 1.0 }
[[variant]]
name = "psc"
set = { shear = { test = "psc" }, "model.beta" = 0.2 }
matrix = { "preparation.sample" = ["dense", "loose"] }
)";

}  // namespace

TEST(CampaignSpec, MatrixTimesVariantsGivesNamedResolvedRuns) {
  const auto s = gp::read_campaign_text(study, "study.toml", ".");
  EXPECT_EQ(s.name, "study");
  EXPECT_EQ(s.jobs, 3);
  EXPECT_EQ(s.threads_per_job, 2);
  ASSERT_EQ(s.runs.size(), 2u * 3u * 3u + 1u + 2u);
  std::set<std::string> names;
  for (const auto& r : s.runs) names.insert(r.name);
  EXPECT_EQ(names.size(), s.runs.size()) << "run names are unique";

  const auto& r = by_name(s, "ctc_dense_beta0.2_s100k");
  EXPECT_EQ(r.lab.shear.test, "ctc");
  EXPECT_EQ(r.lab.preparation.sample, "dense");
  EXPECT_DOUBLE_EQ(r.lab.model.beta, 0.2);
  EXPECT_DOUBLE_EQ(r.lab.isotropic.sigma3, 100e3);
  EXPECT_EQ(r.lab.assembly.n_particles, 500) << "base keys apply to every run";
  EXPECT_EQ(r.lab.seed, 7u);
  EXPECT_TRUE(r.variant.empty());
  ASSERT_EQ(r.varied.size(), 4u);
  EXPECT_EQ(r.varied[2].first, "model.beta");
  EXPECT_EQ(r.varied[2].second, "0.2");
  // config.toml of the run folder: the full resolved config, read back to the same values.
  const auto back = granlab::lab::read_lab_config_text(r.config_text, "config.toml");
  EXPECT_DOUBLE_EQ(back.isotropic.sigma3, 100e3);
  EXPECT_DOUBLE_EQ(back.model.beta, 0.2);
  EXPECT_EQ(back.resolved.to_toml(""), r.lab.resolved.to_toml(""));
  EXPECT_EQ(by_name(s, "ctc_loose_beta0_s50k").lab.preparation.sample, "loose");

  const auto& c = by_name(s, "crush_a");
  EXPECT_EQ(c.variant, "crush_a");
  EXPECT_DOUBLE_EQ(c.lab.model.beta, 0.30);
  EXPECT_DOUBLE_EQ(c.lab.model.zeta_c, 1.0);
  EXPECT_DOUBLE_EQ(c.lab.isotropic.sigma3, 100e3) << "a variant starts from the base";

  const auto& p = by_name(s, "psc_loose");
  EXPECT_EQ(p.lab.shear.test, "psc");
  EXPECT_EQ(p.lab.preparation.sample, "loose");
  EXPECT_DOUBLE_EQ(p.lab.model.beta, 0.2);

  // campaign.csv columns: every varied key, the study axes first.
  const std::vector<std::string> keys{"shear.test", "preparation.sample", "model.beta",
                                      "model.zeta_c", "isotropic.sigma3"};
  EXPECT_EQ(s.varied_keys, keys);
  // The expansion is stable: reading again gives the same names in the same order.
  const auto again = gp::read_campaign_text(study, "study.toml", ".");
  for (std::size_t k = 0; k < s.runs.size(); ++k) EXPECT_EQ(again.runs[k].name, s.runs[k].name);
  EXPECT_NE(gp::campaign_resolved_toml(s).find("name = \"ctc_dense_beta0.2_s100k\""), std::string::npos);
}

TEST(CampaignSpec, BaseFileWithInlineOverridesAndNoMatrixIsOneRun) {
  const auto dir = granlab::testing::scratch_dir("campaign_base");
  granlab::testing::write_file(dir / "test.toml",
                               "title = \"from file\"\n[model]\nbeta = 0.1\n[isotropic]\nsigma3 = 50e3\n");
  granlab::testing::write_file(dir / "c1.toml", "base = \"test.toml\"\n");
  const auto one = gp::read_campaign_file((dir / "c1.toml").string());
  ASSERT_EQ(one.runs.size(), 1u);
  EXPECT_EQ(one.runs[0].name, "c1") << "a campaign without matrix is one run named after it";
  EXPECT_DOUBLE_EQ(one.runs[0].lab.model.beta, 0.1);

  granlab::testing::write_file(dir / "c2.toml",
                               "[base]\nfile = \"test.toml\"\n[base.isotropic]\nsigma3 = 200e3\n");
  const auto two = gp::read_campaign_file((dir / "c2.toml").string());
  ASSERT_EQ(two.runs.size(), 1u);
  EXPECT_DOUBLE_EQ(two.runs[0].lab.isotropic.sigma3, 200e3) << "the inline table wins";
  EXPECT_DOUBLE_EQ(two.runs[0].lab.model.beta, 0.1) << "the file's other keys stay";
  EXPECT_EQ(two.runs[0].lab.title, "from file");
}

TEST(CampaignSpec, BadKeyOrValueInAnyRunIsReportedWithTheRunName) {
  const std::string bad_variant = std::string(study) +
                                  "[[variant]]\nname = \"oops\"\nset = { \"model.betta\" = 0.3 }\n";
  const std::string m = error_of(bad_variant);
  EXPECT_NE(m.find("run oops"), std::string::npos) << m;
  EXPECT_NE(m.find("model.betta"), std::string::npos) << m;

  const std::string range = error_of("[matrix]\n\"model.beta\" = [0.1, -0.2]\n");
  EXPECT_NE(range.find("run beta-0.2"), std::string::npos) << range;
  EXPECT_NE(range.find("model.beta"), std::string::npos) << range;

  const std::string type = error_of("[matrix]\n\"preparation.sample\" = [\"dense\", \"medium\"]\n");
  EXPECT_NE(type.find("run medium"), std::string::npos) << type;
  EXPECT_NE(type.find("\"loose\""), std::string::npos) << "names the allowed values: " << type;
}

TEST(CampaignSpec, UnknownCampaignKeysAndMalformedEntriesAreRefused) {
  EXPECT_NE(error_of("[matrx]\n\"model.beta\" = [0]\n").find("unknown campaign key 'matrx'"),
            std::string::npos);
  EXPECT_NE(error_of("[campaign]\njob = 2\n").find("campaign.job"), std::string::npos);
  EXPECT_NE(error_of("[[variant]]\nname = \"a\"\nsett = {}\n").find("unknown campaign key 'sett'"),
            std::string::npos);
  EXPECT_NE(error_of("[[variant]]\nset = {}\n").find("name is missing"), std::string::npos);
  EXPECT_NE(error_of("[matrix]\n\"model.beta\" = 0.2\n").find("non-empty list"), std::string::npos);
  EXPECT_NE(error_of("[[variant]]\nname = \"a\"\n[[variant]]\nname = \"a\"\n").find("two runs are named 'a'"),
            std::string::npos);
  EXPECT_NE(error_of("[[variant]]\nname = \"a\"\nfrom_state = \"nowhere.state\"\n").find("no such file"),
            std::string::npos);
  EXPECT_NE(error_of("[campaign]\njobs = 0\n").find("campaign.jobs"), std::string::npos);
}

// Counted before the matrix is expanded: 8 keys x 8 values would be 16.8 million runs.
TEST(CampaignSpec, MoreThanAThousandRunsAreRefusedBeforeTheMatrixIsExpanded) {
  std::string huge = "[matrix]\n";
  for (const char* key : {"model.beta", "model.mu", "model.zeta_c", "model.xi", "seed",
                          "isotropic.sigma3", "shear.strain_rate", "model.E"})
    huge += fmt::format("\"{}\" = [1, 2, 3, 4, 5, 6, 7, 8]\n", key);
  EXPECT_NE(error_of(huge).find("[matrix] makes the campaign more than 1000 runs"), std::string::npos);
  std::string variants = "[matrix]\n\"seed\" = [1, 2]\n";
  for (int k = 0; k < 1000; ++k) variants += fmt::format("[[variant]]\nname = \"v{}\"\n", k);
  EXPECT_NE(error_of(variants).find("variant 'v998' makes the campaign more than 1000 runs"),
            std::string::npos);
}

TEST(CampaignSpec, RunsDifferingOnlyAfterPreparationShareOneKey) {
  const auto s = gp::read_campaign_text(R"(
[matrix]
"model.beta" = [0.0, 0.3]
"isotropic.sigma3" = [50e3, 200e3]
"shear.test" = ["ctc", "psc"]
"model.zeta_c" = [1.0, 4.0]
"model.mu" = [0.5, 0.3]
[[variant]]
name = "no_twist"
set = { "model.twisting" = false, "model.equal_stiffness" = true, "shear.strain_rate" = 1e-4 }
[[variant]]
name = "seed2"
set = { seed = 2 }
[[variant]]
name = "loose"
set = { "preparation.sample" = "loose" }
[[variant]]
name = "stiff"
set = { "model.E" = 2e8 }
[[variant]]
name = "prep_friction"
set = { "preparation.mu" = 0.2 }
)", "g.toml", ".");
  std::set<std::string> main_keys;
  for (const auto& r : s.runs)
    if (r.variant.empty() || r.variant == "no_twist") main_keys.insert(r.prep_key);
  EXPECT_EQ(main_keys.size(), 1u) << "beta, sigma3, test, zeta_c, mu, twisting, rate share";
  const std::string shared = *main_keys.begin();
  for (const char* v : {"seed2", "loose", "stiff", "prep_friction"})
    EXPECT_NE(by_name(s, v).prep_key, shared) << v << " changes the prepared sample";
  EXPECT_EQ(shared.rfind("dense_n10000_seed1_", 0), 0u) << shared;
  EXPECT_EQ(by_name(s, "loose").prep_key.rfind("loose_", 0), 0u);

  // The text: what the preparation stages take (lab::PreparationInputs), not the test's law.
  const std::string text = gp::preparation_text(s.runs[0].lab);
  EXPECT_EQ(text, s.runs[0].prep_text);
  EXPECT_NE(text.find("preparation_model.E = "), std::string::npos);
  EXPECT_NE(text.find("preparation_model.beta = 0\n"), std::string::npos);
  EXPECT_NE(text.find("preparation.mu = "), std::string::npos);
  EXPECT_NE(text.find("assembly.psd.d_min = "), std::string::npos);
  EXPECT_NE(text.find("isotropic.stress_tolerance = "), std::string::npos);
  EXPECT_EQ(text.find("engine.threads"), std::string::npos);
  EXPECT_EQ(text.find("isotropic.sigma3"), std::string::npos);
  EXPECT_EQ(text.find("shear."), std::string::npos);
}

// The vertical stage, part of the shared preparation, ends when the top wall is within
// isotropic.stress_tolerance of the vertical stress: two configs differing only there prepare
// different samples, so they must not share one.
TEST(CampaignSpec, StressToleranceOfTheVerticalStageChangesThePreparationKey) {
  const auto a = granlab::lab::read_lab_config_text("[isotropic]\nstress_tolerance = 0.01\n", "a.toml");
  const auto b = granlab::lab::read_lab_config_text("[isotropic]\nstress_tolerance = 0.02\n", "b.toml");
  EXPECT_NE(gp::preparation_key(a), gp::preparation_key(b));
  const auto s = gp::read_campaign_text("[matrix]\n\"isotropic.stress_tolerance\" = [0.01, 0.02]\n",
                                        "t.toml", ".");
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_NE(s.runs[0].prep_key, s.runs[1].prep_key);
}

TEST(CampaignSpec, RunNameLabelsAreReadable) {
  EXPECT_EQ(gp::run_name_label("isotropic.sigma3", toml::value<double>(50e3)), "s50k");
  EXPECT_EQ(gp::run_name_label("model.beta", toml::value<double>(0.2)), "beta0.2");
  EXPECT_EQ(gp::run_name_label("model.beta", toml::value<std::int64_t>(0)), "beta0");
  EXPECT_EQ(gp::run_name_label("preparation.sample", toml::value<std::string>("loose")), "loose");
  EXPECT_EQ(gp::run_name_label("model.twisting", toml::value<bool>(false)), "notwist");
  EXPECT_EQ(gp::run_name_label("engine.local_damping", toml::value<double>(0.5)), "local_damping0.5");
}

// A variant that repeats a run of the matrix (same resolved config) would be run twice and
// counted twice in every fit, the report and the trend checks: it is refused, naming both.
TEST(CampaignSpec, TwoRunsWithTheSameConfigAreRefused) {
  const std::string repeated = R"(
[campaign]
name = "dup"
[base.assembly]
n_particles = 300
[matrix]
"model.beta" = [0.2, 0.3]
[[variant]]
name = "crush_default"
set = { "model.beta" = 0.2, "model.zeta_c" = 2.1 }
)";
  const std::string e = error_of(repeated);
  EXPECT_NE(e.find("'beta0.2'"), std::string::npos) << e;
  EXPECT_NE(e.find("'crush_default'"), std::string::npos) << e;
  EXPECT_NE(e.find("same config"), std::string::npos) << e;
  // The same variant with a ζ_c of its own is a new run.
  std::string distinct = repeated;
  distinct.replace(distinct.find("2.1"), 3, "4.0");
  EXPECT_EQ(error_of(distinct), "");
}

// The shipped study repeats no run.
TEST(CampaignSpec, PaperStudyHasNoRepeatedRun) {
  const std::string dir = std::string(GRANLAB_SOURCE_DIR) + "/examples";
  EXPECT_NO_THROW(gp::read_campaign_file(dir + "/paper_study.toml"));
}
