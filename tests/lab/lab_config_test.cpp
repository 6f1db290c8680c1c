// The lab's config: paper defaults, strict validation, the resolved config round trip.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "lab/lab_config.hpp"

using namespace granlab;
using namespace granlab::lab;

namespace {
std::string error_of(const std::string& text) {
  try {
    read_lab_config_text(text, "test.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LabConfig, DefaultsAreThePapersValues) {
  const LabConfig c = default_lab_config();
  EXPECT_EQ(c.assembly.n_particles, 10000);
  EXPECT_DOUBLE_EQ(c.assembly.box_x, 3.5e-3);
  EXPECT_DOUBLE_EQ(c.assembly.box_y, 3.5e-3);
  EXPECT_DOUBLE_EQ(c.assembly.density, 2.655e13);
  EXPECT_DOUBLE_EQ(c.assembly.psd.d_min_m(), 1.6e-4);
  EXPECT_DOUBLE_EQ(c.assembly.psd.d_max_m(), 2.6e-4);
  EXPECT_DOUBLE_EQ(c.model.E, 1e8);
  EXPECT_DOUBLE_EQ(c.model.xi, 1.5);
  EXPECT_DOUBLE_EQ(c.model.mu, 0.5);
  EXPECT_DOUBLE_EQ(c.model.zeta_c, 2.1);
  EXPECT_DOUBLE_EQ(c.model.c_n, 0.0);
  EXPECT_DOUBLE_EQ(c.engine.dt, 1.32e-2);
  EXPECT_DOUBLE_EQ(c.engine.local_damping, 0.7);
  EXPECT_EQ(c.preparation.void_ratios, (std::vector<double>{0.73, 0.71, 0.69, 0.67, 0.65}));
  EXPECT_DOUBLE_EQ(c.preparation.mu, 0.0);
  EXPECT_DOUBLE_EQ(c.preparation.vertical_stress, 50e3);
  EXPECT_DOUBLE_EQ(c.isotropic.sigma3, 100e3);
  EXPECT_EQ(c.shear.test, "ctc");
  EXPECT_NEAR(c.shear.strain_rate, 0.001 / 60.0, 1e-20);  // 0.1 %/min
  EXPECT_DOUBLE_EQ(c.shear.final_strain, 0.35);
  EXPECT_DOUBLE_EQ(c.wall.mu, 0.0);  // frictionless walls
}

TEST(LabConfig, LoosePresetAndOverrides) {
  const LabConfig c = read_lab_config_text("[preparation]\nsample = \"loose\"\n", "t");
  EXPECT_EQ(c.preparation.void_ratios, (std::vector<double>{0.88, 0.87, 0.86, 0.85, 0.84}));
  EXPECT_DOUBLE_EQ(c.preparation.mu, 1.0);
  const LabConfig d = read_lab_config_text(
      "[preparation]\nsample = \"custom\"\nvoid_ratios = [0.8, 0.7]\nmu = 0.2\n", "t");
  EXPECT_EQ(d.preparation.void_ratios.size(), 2u);
  EXPECT_DOUBLE_EQ(d.preparation.mu, 0.2);
}

TEST(LabConfig, BadInputNamesKeyValueAndWhatIsAllowed) {
  EXPECT_NE(error_of("[model]\nbetta = 0.3\n").find("unknown key 'model.betta'"), std::string::npos);
  EXPECT_NE(error_of("[model]\nbeta = -1\n").find("model.beta = -1: must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of("[shear]\ntest = \"dss\"\n").find("shear.test = \"dss\": must be one of"),
            std::string::npos);
  EXPECT_NE(error_of("[assembly]\nn_particles = 1.5\n").find("assembly.n_particles"),
            std::string::npos);
  EXPECT_NE(error_of("[isotropic]\nsigma3 = \"100 kPa\"\n").find("must be a number"),
            std::string::npos);
  EXPECT_NE(error_of("[preparation]\nsample = \"custom\"\n").find("preparation.void_ratios"),
            std::string::npos);
  EXPECT_NE(error_of("[assembly]\nn_particles = 3\n").find("fewer than the 5 layers"),
            std::string::npos);
  EXPECT_NE(error_of("[shear]\nfinal_strain = 0.1\n").find("beyond shear.final_strain"),
            std::string::npos);
  EXPECT_NE(error_of("[assembly.psd]\nkind = \"table\"\ndiameters = [1e-4]\npercent_finer = [100]\n")
                .find("assembly.psd.percent_finer"),
            std::string::npos);
  EXPECT_NE(error_of("model = 3\n").find("must be a table"), std::string::npos);
  EXPECT_NE(error_of("[model\n").find("TOML syntax error"), std::string::npos);
}

TEST(LabConfig, ResolvedConfigReadsBackToTheSameConfig) {
  const LabConfig a = read_lab_config_text(
      "seed = 7\n[model]\nbeta = 0.2\n[shear]\ntest = \"psc\"\nstrain_rate = 1e-4\n"
      "[assembly.psd]\nkind = \"table\"\ndiameters = [1.0e-4, 2.0e-4, 3.0e-4]\n"
      "percent_finer = [0, 40, 100]\n",
      "a");
  const std::string text = a.resolved.to_toml("round trip");
  const LabConfig b = read_lab_config_text(text, "b");
  EXPECT_EQ(b.resolved.to_toml("round trip"), text);
  EXPECT_EQ(b.seed, 7u);
  EXPECT_DOUBLE_EQ(b.model.beta, 0.2);
  EXPECT_EQ(b.shear.test, "psc");
  EXPECT_TRUE(b.assembly.psd.is_table());
  // every key of the defaults is documented
  const LabConfig defaults = default_lab_config();
  for (const auto& e : defaults.resolved.entries()) {
    EXPECT_FALSE(e.doc.text.empty()) << e.table << "." << e.key;
  }
}

TEST(LabConfig, EmbeddedDefaultTestIsValid) {
  const LabConfig c = read_lab_config_text(embedded_default_test(), "embedded");
  EXPECT_EQ(c.assembly.n_particles, 2000);
  EXPECT_DOUBLE_EQ(c.model.beta, 0.3);
  EXPECT_DOUBLE_EQ(c.isotropic.sigma3, 100e3);
  EXPECT_EQ(c.shear.test, "ctc");
}
