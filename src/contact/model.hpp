#pragma once
// Material-pair parameters of the Jiang–Shen–Wang (2015) contact model (Table 1;
// docs/contact-model.md, "Parameters").
// These are the user's inputs, shared by every contact of a material pair; per-contact
// quantities live in ContactParams (params.hpp) and the history in ContactState (state.hpp).

#include <cstdint>

namespace granlab::contact {

// The seven free parameters of the model and the variant switches (docs/contact-model.md,
// "Parameters").
struct ModelParams {
  double E = 1.0e8;      // particle modulus [Pa]; K_n = 2 r̄ E (Table 1)
  double xi = 1.5;       // stiffness ratio K_n / K_s [-]
  double mu = 0.5;       // inter-particle friction coefficient [-]
  double beta = 0.0;     // shape parameter: disc radius R = β r̄ (Eq. 34) [-]
  double zeta_c = 2.1;   // local crushing parameter: rolling cap ζ_c F_n R / 4 [-]
  double c_n = 0.0;      // normal viscous damping coefficient [N s/m]
  double c_s = 0.0;      // tangential viscous damping coefficient [N s/m]
  bool rolling = true;   // rolling resistance on
  bool twisting = true;  // twisting resistance on (independent of `rolling`)
  bool equal_stiffness = false;  // K_r = K_t = ¼ K_n R² (the paper's Fig. 19 variant)
  std::uint8_t unused[5]{};      // padding made explicit (saved raw in checkpoints: no stray bytes)
};
static_assert(sizeof(ModelParams) == 7 * 8 + 3 + 5, "ModelParams has hidden padding");

// How spheres touch the planar walls (docs/contact-model.md, "Walls"). The paper's walls are
// frictionless: by default a wall contact is a normal spring only, with K_n from the same
// rule as between spheres with r̄ → 2 r_i (a plane is a sphere of infinite radius).
struct WallModel {
  double K_n = 0.0;        // normal stiffness [N/m]; 0 means the rule K_n = 2 (2 r_i) E
  double mu = 0.0;         // wall friction coefficient [-]; 0 = frictionless (no tangential spring)
  bool rolling = false;    // rolling resistance at walls (disc radius R = β · 2 r_i)
  bool twisting = false;   // twisting resistance at walls
  std::uint8_t unused[6]{};  // padding made explicit
};
static_assert(sizeof(WallModel) == 2 * 8 + 2 + 6, "WallModel has hidden padding");

// Viscous damping coefficient c_n from a restitution coefficient η (Eq. 2b), for a contact of
// normal stiffness K_n [N/m] between bodies of reduced mass m* = m_i m_j/(m_i + m_j) [kg]
// (for a wall, m* = m_i). η = 1 gives 0; η must lie in (0, 1].
double normal_damping_from_restitution(double eta, double K_n, double reduced_mass);

}  // namespace granlab::contact
