#include "probe/builtin_paths.hpp"

#include "contact/params.hpp"

namespace granlab::probe {

namespace {

// Append `n` equal steps that take a quantity by `total`, built by `make(delta)`.
template <class Make>
void leg(std::vector<FrameIncrement>& path, int n, double total, Make make) {
  for (int k = 0; k < n; ++k) path.push_back(make(total / n));
}

}  // namespace

std::vector<NamedPath> fig7_paths(const ProbeSetup& setup, int steps_per_leg) {
  const contact::ContactParams p = setup.params();
  const double u0 = 0.005 * setup.r_i;  // preload overlap [m]
  const double Fn = p.K_n * u0;
  const int n = steps_per_leg;
  auto normal = [](double d) { return FrameIncrement{d, {}, {}, 0.0}; };
  auto tangential = [](double d) { return FrameIncrement{0.0, {d, 0, 0}, {}, 0.0}; };
  auto rolling = [](double d) { return FrameIncrement{0.0, {}, {d, 0, 0}, 0.0}; };
  auto twisting = [](double d) { return FrameIncrement{0.0, {}, {}, d}; };

  std::vector<NamedPath> out;
  {  // normal: load to 2 u0, unload to 0 (elastic, no tension)
    NamedPath np{"normal", {}};
    leg(np.steps, n, 2.0 * u0, normal);
    leg(np.steps, n, -2.0 * u0, normal);
    out.push_back(np);
  }
  // A direction with elastic limit `limit` [m or rad]: preload, +2, −4, +2 limits.
  auto cycle = [&](const std::string& name, double limit, auto make) {
    NamedPath np{name, {}};
    leg(np.steps, n / 4, u0, normal);
    leg(np.steps, n, 2.0 * limit, make);
    leg(np.steps, 2 * n, -4.0 * limit, make);
    leg(np.steps, n, 2.0 * limit, make);
    out.push_back(np);
  };
  if (p.K_s > 0.0) cycle("tangential", p.mu * Fn / p.K_s, tangential);
  if (p.K_r > 0.0) cycle("rolling", p.roll_cap_per_Fn * Fn / p.K_r, rolling);
  if (p.K_t > 0.0) cycle("twisting", p.twist_cap_per_Fn * Fn / p.K_t, twisting);
  return out;
}

}  // namespace granlab::probe
