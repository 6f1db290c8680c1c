#include "analysis/energy_partition.hpp"

#include <cmath>
#include <limits>

namespace granlab::analysis {

std::vector<EnergyRow> energy_partition(const TextTable& t) {
  const auto eps = t.numbers("eps_1");
  const auto W = t.numbers("W");
  const auto En = t.numbers("E_n"), Es = t.numbers("E_s"), Er = t.numbers("E_r"),
             Et = t.numbers("E_t"), Ek = t.numbers("E_k");
  const auto Ds = t.numbers("D_s"), Dr = t.numbers("D_r"), Dt = t.numbers("D_t"),
             Dd = t.numbers("D_damp"), Dv = t.numbers("D_visc");
  std::vector<EnergyRow> rows(eps.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EnergyRow& r = rows[k];
    r.eps_1 = eps[k];
    r.W = W[k];
    r.E_n = En[k];
    r.E_s = Es[k];
    r.E_r = Er[k];
    r.E_t = Et[k];
    r.dE_n = En[k] - En[0];
    r.dE_s = Es[k] - Es[0];
    r.dE_r = Er[k] - Er[0];
    r.dE_t = Et[k] - Et[0];
    r.dE_k = Ek[k] - Ek[0];
    r.D_s = Ds[k];
    r.D_r = Dr[k];
    r.D_t = Dt[k];
    r.D_damp = Dd[k];
    r.D_visc = Dv[k];
  }
  return rows;
}

double energy_share(double x, double W, double W_max_abs, double min_fraction) {
  if (!(std::abs(W) > min_fraction * W_max_abs) || W == 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return x / W;
}

}  // namespace granlab::analysis
