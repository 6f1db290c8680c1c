// Particle size distributions: gradation of generated sets against the analytic answers.
#include "lab/psd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"

using namespace granlab::lab;

namespace {

// Mass quantile of a distribution uniform by number in [a, b]: F(d) = (d⁴ − a⁴)/(b⁴ − a⁴).
double uniform_mass_quantile(double a, double b, double fraction) {
  return std::pow(std::pow(a, 4) + fraction * (std::pow(b, 4) - std::pow(a, 4)), 0.25);
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const granlab::Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Random, StandardEngineAndPortableUniform) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 is fixed.
  Rng rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
  // uniform01 uses the top 53 bits: the first default output 14514284786278117030 maps to
  // floor(x / 2^11) / 2^53 = 0.78682...
  Rng r2;
  const double u = uniform01(r2);
  EXPECT_EQ(u, static_cast<double>(14514284786278117030ULL >> 11) / 9007199254740992.0);
  EXPECT_NEAR(u, 14514284786278117030.0 / 18446744073709551616.0, 1e-15);
}

TEST(Psd, DefaultUniformMatchesSpecGradation) {
  // docs/lab.md, "Assembly": uniform by number in 0.16–0.26 mm gives C_u = 1.30, D50 = 0.226 mm.
  const std::vector<double> d = generate_diameters(Psd{}, 10000, 2024);
  ASSERT_EQ(d.size(), 10000u);
  EXPECT_GE(*std::min_element(d.begin(), d.end()), 0.16e-3);
  EXPECT_LT(*std::max_element(d.begin(), d.end()), 0.26e-3);
  const Gradation g = gradation(d);
  EXPECT_NEAR(g.cu, 1.30, 0.01);
  EXPECT_NEAR(g.d50_m, 0.226e-3, 0.002e-3);
  // Analytic mass quantiles: D10 = 0.1799 mm, D60 = 0.2341 mm.
  EXPECT_NEAR(g.d10_m, uniform_mass_quantile(0.16e-3, 0.26e-3, 0.1), 0.002e-3);
  EXPECT_NEAR(g.d60_m, uniform_mass_quantile(0.16e-3, 0.26e-3, 0.6), 0.002e-3);
  EXPECT_NEAR(uniform_mass_quantile(0.16e-3, 0.26e-3, 0.6) / uniform_mass_quantile(0.16e-3, 0.26e-3, 0.1), 1.30, 0.005);
}

TEST(Psd, ReproducibleFromSeed) {
  const Psd psd = Psd::uniform_by_number(0.1e-3, 0.3e-3);
  EXPECT_EQ(generate_diameters(psd, 100, 7), generate_diameters(psd, 100, 7));
  EXPECT_NE(generate_diameters(psd, 100, 7), generate_diameters(psd, 100, 8));
}

TEST(Psd, TableReproducesItsPercentFinerCurve) {
  const std::vector<PsdRow> table{
      {0.10e-3, 0.0}, {0.15e-3, 10.0}, {0.20e-3, 40.0}, {0.25e-3, 80.0}, {0.35e-3, 100.0}};
  const Psd psd = Psd::from_table(table);
  const std::vector<double> d = generate_diameters(psd, 20000, 99);
  const std::vector<double> sieves{0.12e-3, 0.15e-3, 0.175e-3, 0.20e-3, 0.225e-3, 0.25e-3, 0.30e-3};
  const std::vector<PsdRow> curve = percent_finer_curve(d, sieves);
  ASSERT_EQ(curve.size(), sieves.size());
  for (const PsdRow& row : curve) {
    // The table itself, interpolated linearly in d (e.g. 60 % at 0.225 mm).
    EXPECT_NEAR(row.percent_finer, psd_percent_finer(psd, row.diameter_m), 1.5) << row.diameter_m;
  }
  EXPECT_DOUBLE_EQ(psd_percent_finer(psd, 0.225e-3), 60.0);
  EXPECT_DOUBLE_EQ(percent_finer_curve(d, std::vector<double>{0.35e-3})[0].percent_finer, 100.0);
  EXPECT_DOUBLE_EQ(percent_finer_curve(d, std::vector<double>{0.099e-3})[0].percent_finer, 0.0);
}

TEST(Psd, TableMassToNumberConversion) {
  // One interval 0.1–0.2 mm, linear in mass: the number density is ∝ d⁻³, so the NUMBER
  // fraction finer than 0.15 mm is (a⁻² − d⁻²)/(a⁻² − b⁻²) = (100 − 44.44)/(100 − 25) = 0.7407
  // (in mm⁻²), while the MASS fraction finer is 50 %.
  const Psd psd = Psd::from_table({{0.1e-3, 0.0}, {0.2e-3, 100.0}});
  const std::vector<double> d = generate_diameters(psd, 20000, 5);
  const double n_below =
      static_cast<double>(std::count_if(d.begin(), d.end(), [](double v) { return v <= 0.15e-3; }));
  EXPECT_NEAR(n_below / 20000.0, (100.0 - 1.0 / 0.0225) / 75.0, 0.01);
  EXPECT_NEAR(percent_finer_curve(d, std::vector<double>{0.15e-3})[0].percent_finer, 50.0, 1.0);
}

TEST(Psd, UniformPercentFinerIsQuarticInDiameter) {
  // F(d) = (d⁴ − a⁴)/(b⁴ − a⁴): for a = 1, b = 2 mm at 1.5 mm: (5.0625 − 1)/15 = 27.08 %.
  const Psd psd = Psd::uniform_by_number(1e-3, 2e-3);
  EXPECT_NEAR(psd_percent_finer(psd, 1.5e-3), 100.0 * 4.0625 / 15.0, 1e-9);
}

TEST(Psd, ValidationErrorsNameTheFault) {
  EXPECT_NE(message_of([] { Psd::from_table({{0.1e-3, 0.0}, {0.1e-3, 100.0}}); }).find("row 2"),
            std::string::npos);  // diameters not increasing
  EXPECT_NE(message_of([] { Psd::from_table({{0.1e-3, 0.0}, {0.2e-3, 60.0}, {0.3e-3, 50.0}}); })
                .find("must not decrease"),
            std::string::npos);
  EXPECT_NE(message_of([] { Psd::from_table({{0.1e-3, 0.0}, {0.2e-3, 120.0}}); }).find("0–100"),
            std::string::npos);
  EXPECT_NE(message_of([] { Psd::from_table({{0.1e-3, 0.0}, {0.2e-3, 90.0}}); }).find("100"),
            std::string::npos);  // last row not 100
  EXPECT_NE(message_of([] { Psd::from_table({{0.1e-3, 5.0}, {0.2e-3, 100.0}}); }).find("row 1"),
            std::string::npos);  // first row not 0
  EXPECT_NE(message_of([] { Psd::from_table({{-0.1e-3, 0.0}, {0.2e-3, 100.0}}); }).find("> 0"),
            std::string::npos);
  EXPECT_THROW(Psd::from_table({{0.1e-3, 0.0}}), granlab::Error);
  EXPECT_THROW(Psd::uniform_by_number(0.0, 1e-3), granlab::Error);
  EXPECT_THROW(Psd::uniform_by_number(2e-3, 1e-3), granlab::Error);
  EXPECT_THROW(gradation(std::vector<double>{}), granlab::Error);
}

TEST(Psd, GradationOfAHandMadeSet) {
  // Masses ∝ d³: diameters 1, 2 (mass 1, 8; total 9): D10 = 1 (1/9 = 11 % ≥ 10 %), D50 = 2.
  const std::vector<double> d{2.0, 1.0};
  EXPECT_EQ(mass_quantile_diameter(d, 10.0), 1.0);
  EXPECT_EQ(mass_quantile_diameter(d, 12.0), 2.0);
  EXPECT_EQ(gradation(d).d50_m, 2.0);
}
