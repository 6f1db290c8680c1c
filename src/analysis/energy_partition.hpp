#pragma once
// Energy partition over a shear test (docs/figures.md, "Energy partition"; paper Fig. 20):
// stored elastic energy by direction (change since the start of shearing), dissipation by
// mechanism (cumulative), each as a share of the boundary work W. All energies are densities
// [J/m³].

#include <vector>

#include "analysis/table.hpp"

namespace granlab::analysis {

struct EnergyRow {
  double eps_1 = 0.0;  // axial strain [-]
  double W = 0.0;      // boundary work since the start of shearing [J/m³]
  double E_n = 0.0, E_s = 0.0, E_r = 0.0, E_t = 0.0;  // stored elastic energy (current) [J/m³]
  double dE_n = 0.0, dE_s = 0.0, dE_r = 0.0, dE_t = 0.0, dE_k = 0.0;  // change since the first row
  double D_s = 0.0, D_r = 0.0, D_t = 0.0, D_damp = 0.0, D_visc = 0.0;  // cumulative [J/m³]
};

// From the shear rows of history.csv (columns eps_1, W, E_n, E_s, E_r, E_t, E_k, D_s, D_r, D_t,
// D_damp, D_visc). The first row is the reference of the changes (the start of shearing).
std::vector<EnergyRow> energy_partition(const TextTable& shear_rows);

// x / W where |W| exceeds `min_fraction` of the largest |W| of the test, NaN elsewhere (near
// the start W → 0 and a share means nothing).
double energy_share(double x, double W, double W_max_abs, double min_fraction = 0.02);

}  // namespace granlab::analysis
