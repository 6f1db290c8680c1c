// FIRE relaxation after a step (config.hpp: FireSettings; Bitzek et al. 2006).

#include <cmath>

#include "engine/reduction.hpp"
#include "engine/simulation.hpp"

namespace granlab::engine {

namespace {
struct FireSums {
  double power = 0.0;     // Σ F·v + M·ω [W]
  double v2 = 0.0, f2 = 0.0, w2 = 0.0, m2 = 0.0;  // Σ |v|², |F|², |ω|², |M|²
  double kinetic = 0.0;   // Σ ½ m v² + ½ I ω² [J]
  FireSums& operator+=(const FireSums& o) {
    power += o.power;
    v2 += o.v2;
    f2 += o.f2;
    w2 += o.w2;
    m2 += o.m2;
    kinetic += o.kinetic;
    return *this;
  }
};
}  // namespace

void Simulation::set_fire(const FireSettings& f) {
  cfg_.fire = f;
  fire_ = FireState{};
  fire_.alpha = f.alpha_start;
}

void Simulation::relax_fire() {
  const FireSettings& fs = cfg_.fire;
  const std::size_t n = P_.size();
  // The force that drives a particle: the unbalanced force and moment, plus local damping if any.
  const FireSums s = block_sum<FireSums>(n, [&](std::size_t i) {
    const Vec3 f = P_.force[i] + P_.damping_force[i];
    const Vec3 m = P_.torque[i] + P_.damping_torque[i];
    FireSums t;
    t.power = dot(f, P_.v[i]) + dot(m, P_.w[i]);
    t.v2 = norm2(P_.v[i]);
    t.f2 = norm2(f);
    t.w2 = norm2(P_.w[i]);
    t.m2 = norm2(m);
    t.kinetic = 0.5 * P_.mass[i] * t.v2 + 0.5 * P_.inertia[i] * t.w2;
    return t;
  });
  double removed = 0.0;  // kinetic energy taken out [J]
  if (s.power > 0.0) {
    const double a = fire_.alpha;
    const double cv = s.f2 > 0.0 ? a * std::sqrt(s.v2 / s.f2) : 0.0;
    const double cw = s.m2 > 0.0 ? a * std::sqrt(s.w2 / s.m2) : 0.0;
    const double kinetic_after = block_sum<double>(n, [&](std::size_t i) {
      const Vec3 f = P_.force[i] + P_.damping_force[i];
      const Vec3 m = P_.torque[i] + P_.damping_torque[i];
      P_.v[i] = P_.v[i] * (1.0 - a) + f * cv;
      P_.w[i] = P_.w[i] * (1.0 - a) + m * cw;
      return 0.5 * P_.mass[i] * norm2(P_.v[i]) + 0.5 * P_.inertia[i] * norm2(P_.w[i]);
    });
    removed = s.kinetic - kinetic_after;
    if (++fire_.downhill > fs.n_min) fire_.alpha *= fs.f_alpha;
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      P_.v[i] = Vec3{};
      P_.w[i] = Vec3{};
    }
    removed = s.kinetic;
    fire_.alpha = fs.alpha_start;
    fire_.downhill = 0;
    ++fire_.freezes;
  }
  if (cfg_.ledger) ledger_.D_damp += removed;
}

}  // namespace granlab::engine
