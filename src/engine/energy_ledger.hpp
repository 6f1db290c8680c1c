#pragma once
// The energy ledger (docs/engine.md, "Energy ledger"): stored, dissipated and supplied energy
// of the whole system, summed over sphere–sphere contacts, wall contacts, particles and walls.
// All [J].
//
//   W + W_g + W_model = ΔE_e + D_p + D_d + D_v + ΔE_k
//
// W: boundary work of the walls, Σ F_w · Δu_w with F_w the force a wall exerts on the particles
//    (trapezoidal mean of the forces at both ends of the step); W_g: work of gravity; W_model:
//    the jump of stored elastic energy when set_model() changes the stiffnesses of existing
//    contacts (an external input); ΔE_e: change of elastic energy (normal + tangential +
//    rolling + twisting); D_p: plastic dissipation (sliding + rolling + twisting); D_d: local
//    damping, −½(F_d⁰ + F_d¹)·Δx − ½(M_d⁰ + M_d¹)·Δθ per particle and step; D_v: the contact
//    dashpots; ΔE_k: change of kinetic energy (translation + rotation), from the start.

namespace granlab::engine {

struct ElasticParts {
  double normal = 0.0, tangential = 0.0, rolling = 0.0, twisting = 0.0;
  double total() const { return normal + tangential + rolling + twisting; }
};

struct EnergyLedger {
  // Current values.
  ElasticParts elastic;             // stored in all contacts (walls included)
  double kinetic_translation = 0.0;  // Σ ½ m v²
  double kinetic_rotation = 0.0;     // Σ ½ I ω²
  // Values at the start of the ledger (reset_ledger()).
  double elastic_start = 0.0;
  double kinetic_start = 0.0;
  // Cumulative since the start.
  double plastic_sliding = 0.0;
  double plastic_rolling = 0.0;
  double plastic_twisting = 0.0;
  double viscous = 0.0;          // all dashpots
  double local_damping = 0.0;    // D_d
  double boundary_work = 0.0;    // W (all walls)
  double gravity_work = 0.0;     // W_g
  double model_change = 0.0;     // W_model
  double wall_plastic = 0.0;     // the part of the plastic terms from wall contacts (info)

  double kinetic() const { return kinetic_translation + kinetic_rotation; }
  double plastic() const { return plastic_sliding + plastic_rolling + plastic_twisting; }
  double supplied() const { return boundary_work + gravity_work + model_change; }
  // W + W_g + W_model − (ΔE_e + D_p + D_d + D_v + ΔE_k)
  double residual() const {
    return supplied() - ((elastic.total() - elastic_start) + plastic() + local_damping + viscous +
                         (kinetic() - kinetic_start));
  }
  // |residual| / max(|W + W_g + W_model|, E_e,start + E_k,start, 1e-300): relative to the work
  // supplied, or, in a closed system without work, to the initial energy.
  double balance_error() const;
};

}  // namespace granlab::engine
