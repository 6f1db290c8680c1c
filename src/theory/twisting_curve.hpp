#pragma once
// The twisting reference curve of Jiang, Shen & Wang (2015), Eq. 30 (paper Fig. 6).
//
// Dimensionless: rotations in units of theta_t0 = mu F_n / (K_s R) (the twist at which the rim
// of the contact disc starts to slip, Eq. 27) and moments in units of M_t0 = mu F_n R / 2
// (Eq. 27). With K_t = K_s R^2 / 2 the elastic branch is M = theta.

namespace granlab::theory {

// The reference M_t / M_t0 at theta_t / theta_t0 >= 0: M = theta for theta <= 1 (Eq. 27),
// M = 4/3 - (1/3) theta^-3 beyond (Eq. 30); 4/3 at +infinity. Throws std::invalid_argument
// for negative or NaN input.
double twisting_moment(double theta_ratio);

}  // namespace granlab::theory
