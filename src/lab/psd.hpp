#pragma once
// Particle size distributions (docs/lab.md, "Assembly"; the paper's Fig. 9): how the diameters of
// an assembly are drawn, and the gradation statistics (D10, D50, D60, C_u, % finer by weight) of
// a generated set. Diameters in metres throughout.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "lab/uniform_random.hpp"

namespace granlab::lab {

// One row of a gradation table: the mass percentage of the material finer than diameter_m.
struct PsdRow {
  double diameter_m = 0.0;     // sieve diameter [m]
  double percent_finer = 0.0;  // % finer by weight (mass) [0–100]
};

// A particle size distribution. Two kinds:
//  - uniform by number between d_min and d_max (default 0.16–0.26 mm, docs/lab.md, "Assembly");
//  - a table of (diameter, % finer by weight). The % finer is interpolated LINEARLY IN DIAMETER
//    between rows, i.e. the mass density per unit diameter is constant within each row interval;
//    the number density is then ∝ mass density / d³ (a particle of diameter d has mass ∝ d³),
//    so within interval k the diameters follow n(d) ∝ (ΔF_k/Δd_k) d⁻³ and are sampled exactly by
//    inverting that cumulative distribution (see psd.cpp). The first row must be at 0 % (it is
//    the smallest diameter of the set) and the last at 100 % (the largest).
class Psd {
 public:
  // Default: uniform by number in 0.16–0.26 mm (C_u = 1.30, D50 = 0.226 mm; docs/lab.md,
  // "Assembly").
  Psd();

  // Throws granlab::Error unless 0 < d_min_m <= d_max_m.
  static Psd uniform_by_number(double d_min_m, double d_max_m);
  // Throws granlab::Error (naming the row and the value) when: fewer than 2 rows; a diameter
  // <= 0; diameters not strictly increasing; % finer outside 0–100 or decreasing; first row not
  // 0 %; last row not 100 %.
  static Psd from_table(std::vector<PsdRow> rows);

  bool is_table() const { return !rows_.empty(); }
  double d_min_m() const { return d_min_m_; }
  double d_max_m() const { return d_max_m_; }
  const std::vector<PsdRow>& rows() const { return rows_; }

  // One diameter [m] drawn from the distribution (uses 2 draws for a table, 1 for uniform).
  double sample(Rng& rng) const;

 private:
  double d_min_m_ = 0.16e-3;
  double d_max_m_ = 0.26e-3;
  std::vector<PsdRow> rows_;                 // empty for uniform-by-number
  std::vector<double> cumulative_number_;    // per table interval: cumulative number weight
};

// `count` diameters [m] drawn from `psd` with a std::mt19937_64 seeded with `seed`
// (reproducible across standard libraries, see uniform_random.hpp).
std::vector<double> generate_diameters(const Psd& psd, std::size_t count, std::uint64_t seed);

// --- gradation statistics of a generated set (by mass, i.e. weights ∝ d³) -------------------

// D_x [m]: the smallest diameter of the set such that the particles of that diameter or smaller
// hold at least `percent` % of the total mass (the empirical mass quantile, no interpolation).
// Throws granlab::Error for an empty set or percent outside (0, 100].
double mass_quantile_diameter(std::span<const double> diameters_m, double percent);

struct Gradation {
  double d10_m = 0.0;
  double d50_m = 0.0;
  double d60_m = 0.0;
  double cu = 0.0;  // coefficient of uniformity C_u = D60 / D10 (docs/measurements.md,
                    // "Particle generation")
};
Gradation gradation(std::span<const double> diameters_m);

// % finer by weight of the set at each of the given sieve diameters [m]: 100 × mass of the
// particles with d <= sieve / total mass (for the Fig. 9 curve).
std::vector<PsdRow> percent_finer_curve(std::span<const double> diameters_m,
                                        std::span<const double> sieve_diameters_m);

// % finer by weight that the distribution itself prescribes at diameter d [m] (for a uniform
// distribution by number: F(d) = (d⁴ − a⁴)/(b⁴ − a⁴), from ∫ n(d) d³ dd with n constant).
double psd_percent_finer(const Psd& psd, double d_m);

}  // namespace granlab::lab
