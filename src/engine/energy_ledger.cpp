#include "engine/energy_ledger.hpp"

#include <algorithm>
#include <cmath>

namespace granlab::engine {

double EnergyLedger::balance_error() const {
  const double scale = std::max({std::abs(supplied()), E_e_start + E_k_start, 1e-300});
  return std::abs(residual()) / scale;
}

}  // namespace granlab::engine
