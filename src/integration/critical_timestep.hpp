#pragma once
// Critical time step of an explicit scheme for the translational and rotational modes.
//
// Estimate (documented in docs/engine.md): each particle is a mass on springs. Its
// translational stiffness k_t is the sum over its contacts of K_n (the largest eigenvalue of
// one contact's 3×3 stiffness, K_n ≥ K_s for ξ ≥ 1); its rotational stiffness k_r is the sum
// of K_s r² (tangential spring through the particle radius r, not the shorter branch length
// r' = r − u_n/2: a slightly larger k_r, a slightly smaller Δt_crit) + K_r + K_t. Then
//   Δt_crit = min over particles of min(√(m / k_t), √(I / k_r)).
// For velocity Verlet a single oscillator is stable for Δt < 2/ω = 2√(m/k); with coupled
// neighbours Gershgorin bounds ω²_max ≤ 2 k/m, so Δt < √2 Δt_crit is guaranteed stable.

#include <limits>
#include <span>

namespace granlab::integration {

struct CriticalStep {
  double dt_crit = std::numeric_limits<double>::infinity();  // [s]
  std::size_t particle = 0;   // index of the particle that sets it
  bool rotational = false;    // set by the rotational mode
};

// From per-particle mass [kg], inertia [kg m²] and stiffness sums k_t [N/m], k_r [N m/rad].
// Particles without stiffness are skipped.
CriticalStep critical_time_step(std::span<const double> mass, std::span<const double> inertia,
                                std::span<const double> k_trans, std::span<const double> k_rot);

// The factor on Δt_crit below which the step is guaranteed stable (√2, see above).
inline constexpr double kStableFactor = 1.4142135623730951;

}  // namespace granlab::integration
