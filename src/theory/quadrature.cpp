#include "theory/quadrature.hpp"

#include <cmath>
#include <stdexcept>

namespace granlab::theory {

namespace {

// Every panel is split at least this many times before the tolerance test may accept it, so
// that a coincidentally small first difference cannot end the recursion early.
constexpr int kMinSplits = 4;

struct Simpson {
  const std::function<double(double)>& f;
  int max_depth;
  long max_evaluations;
  QuadratureResult result;

  double eval(double x) {
    ++result.evaluations;
    return f(x);
  }

  // Panel [lo, hi] with f(lo), f(mid), f(hi) already known and its one-panel Simpson value.
  void panel(double lo, double f_lo, double mid, double f_mid, double hi, double f_hi, double whole,
             double tolerance, int depth) {
    const double left_mid = 0.5 * (lo + mid);
    const double right_mid = 0.5 * (mid + hi);
    const double f_left_mid = eval(left_mid);
    const double f_right_mid = eval(right_mid);
    const double left = (mid - lo) / 6.0 * (f_lo + 4.0 * f_left_mid + f_mid);
    const double right = (hi - mid) / 6.0 * (f_mid + 4.0 * f_right_mid + f_hi);
    const double delta = left + right - whole;
    const bool deep_enough = max_depth - depth >= kMinSplits;
    const bool accurate = std::abs(delta) <= 15.0 * tolerance;
    const bool exhausted = depth <= 0 || result.evaluations >= max_evaluations;
    if ((deep_enough && accurate) || exhausted) {
      if (!accurate) result.converged = false;
      result.value += left + right + delta / 15.0;
      result.error_estimate += std::abs(delta) / 15.0;
      return;
    }
    panel(lo, f_lo, left_mid, f_left_mid, mid, f_mid, left, 0.5 * tolerance, depth - 1);
    panel(mid, f_mid, right_mid, f_right_mid, hi, f_hi, right, 0.5 * tolerance, depth - 1);
  }
};

}  // namespace

QuadratureResult integrate_adaptive_simpson(const std::function<double(double)>& f, double lo,
                                            double hi, double tolerance, int max_depth,
                                            long max_evaluations) {
  if (!(tolerance > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || max_depth < kMinSplits) {
    throw std::invalid_argument(
        "integrate_adaptive_simpson: need finite limits, tolerance > 0 and max_depth >= 4");
  }
  Simpson s{f, max_depth, max_evaluations, QuadratureResult{}};
  if (lo == hi) return s.result;
  const double mid = 0.5 * (lo + hi);
  const double f_lo = s.eval(lo);
  const double f_mid = s.eval(mid);
  const double f_hi = s.eval(hi);
  const double whole = (hi - lo) / 6.0 * (f_lo + 4.0 * f_mid + f_hi);
  s.panel(lo, f_lo, mid, f_mid, hi, f_hi, whole, tolerance, max_depth);
  return s.result;
}

}  // namespace granlab::theory
