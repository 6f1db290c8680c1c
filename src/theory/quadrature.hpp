#pragma once
// Adaptive Simpson quadrature with Richardson extrapolation (used for the equal-work integrals).

#include <functional>

namespace granlab::theory {

struct QuadratureResult {
  double value = 0.0;           // the integral
  double error_estimate = 0.0;  // sum of |S2 - S1| / 15 over the accepted panels
  long evaluations = 0;         // integrand evaluations
  bool converged = true;        // false if some panel hit the depth limit before the tolerance
};

// Integral of f over [lo, hi] to an absolute tolerance `tolerance` (> 0). A panel is accepted
// when |S(left) + S(right) - S(whole)| <= 15 tol_panel (tol_panel halves with each split), and
// its value is then Richardson-corrected. Panels at max_depth, or once max_evaluations is used
// up (rounding noise in f can make a tolerance unreachable), are accepted as they are and
// `converged` is cleared.
QuadratureResult integrate_adaptive_simpson(const std::function<double(double)>& f, double lo,
                                            double hi, double tolerance, int max_depth = 40,
                                            long max_evaluations = 4'000'000);

}  // namespace granlab::theory
