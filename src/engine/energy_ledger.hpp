#pragma once
// The energy ledger (docs/engine.md, "Energy ledger"): stored, dissipated and supplied energy
// of the whole system, summed over sphere–sphere contacts, wall contacts, particles and walls.
// All [J].
//
//   W + W_g + W_model = ΔE_e + D_p + D_damp + D_visc + ΔE_k
//
// W: boundary work of the walls, Σ F_w · Δu_w with F_w the force a wall exerts on the particles
//    (trapezoidal mean of the forces at both ends of the step); W_g: work of gravity; W_model:
//    the jump of stored elastic energy when set_model() changes the stiffnesses of existing
//    contacts (an external input); ΔE_e: change of elastic energy (normal + tangential +
//    rolling + twisting); D_p: plastic dissipation (D_s + D_r + D_t: sliding, rolling, twisting);
//    D_damp: local damping, −½(F_d⁰ + F_d¹)·Δx − ½(M_d⁰ + M_d¹)·Δθ per particle and step; D_visc:
//    the contact dashpots; ΔE_k: change of kinetic energy (translation + rotation), from the start.

#include "contact/law.hpp"

namespace granlab::engine {

// The names are those of the whole chain, from the law (contact::ElasticEnergy,
// contact::Dissipation) to a sample's state and the history.csv columns (docs/outputs.md).
struct EnergyLedger {
  // Current values.
  contact::ElasticEnergy elastic;  // E_n, E_s, E_r, E_t: stored in all contacts (walls included)
  double E_k_translation = 0.0;    // Σ ½ m v²
  double E_k_rotation = 0.0;       // Σ ½ I ω²
  // Values at the start of the ledger (reset_ledger()).
  double E_e_start = 0.0;
  double E_k_start = 0.0;
  // Cumulative since the start.
  contact::Dissipation dissipated;  // D_s, D_r, D_t (plastic) and D_visc (all dashpots)
  double D_damp = 0.0;              // local damping (and the energy FIRE removes)
  double W = 0.0;                   // boundary work of all walls
  double W_g = 0.0;                 // work of gravity
  double W_model = 0.0;             // jump of stored energy when set_model() changes stiffnesses
  double D_p_walls = 0.0;           // the part of D_p from wall contacts (info)

  double E_k() const { return E_k_translation + E_k_rotation; }
  double D_p() const { return dissipated.D_s + dissipated.D_r + dissipated.D_t; }
  double supplied() const { return W + W_g + W_model; }
  // W + W_g + W_model − (ΔE_e + D_p + D_damp + D_visc + ΔE_k)
  double residual() const {
    return supplied() -
           ((elastic.total() - E_e_start) + D_p() + D_damp + dissipated.D_visc + (E_k() - E_k_start));
  }
  // |residual| / max(|W + W_g + W_model|, E_e,start + E_k,start, 1e-300): relative to the work
  // supplied, or, in a closed system without work, to the initial energy.
  double balance_error() const;
};

}  // namespace granlab::engine
