#pragma once
// Small assemblies for the engine tests: spheres on a jittered cubic lattice.

#include <cmath>
#include <random>

#include "engine/simulation.hpp"

namespace granlab::engine::testing {

struct Lattice {
  int nx = 5, ny = 5, nz = 5;
  double radius = 1e-4;      // mean radius [m]
  double spread = 0.1;       // radii uniform in r (1 ± spread)
  double spacing = 2.1e-4;   // lattice spacing [m]
  double density = 2.655e13;  // [kg/m³]
  double speed = 0.0;        // random initial speeds up to this [m/s]
  double spin = 0.0;         // random initial angular speeds up to this [rad/s]
  unsigned seed = 42;
};

// Particles and the box that just holds them (half a spacing of margin each side).
inline std::pair<ParticleSet, Box> make_lattice(const Lattice& L, std::array<bool, 3> periodic = {}) {
  std::mt19937_64 rng(L.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleSet ps;
  for (int k = 0; k < L.nz; ++k)
    for (int j = 0; j < L.ny; ++j)
      for (int i = 0; i < L.nx; ++i) {
        const Vec3 x{(i + 0.5) * L.spacing, (j + 0.5) * L.spacing, (k + 0.5) * L.spacing};
        const double r = L.radius * (1.0 + L.spread * u(rng));
        const Vec3 v{L.speed * u(rng), L.speed * u(rng), L.speed * u(rng)};
        const Vec3 w{L.spin * u(rng), L.spin * u(rng), L.spin * u(rng)};
        ps.add_particle(x, r, L.density, k, v, w);
      }
  Box box{{0, 0, 0}, {L.nx * L.spacing, L.ny * L.spacing, L.nz * L.spacing}, periodic};
  return {std::move(ps), box};
}

// A config with the paper's model and a step well inside the stable range for Lattice().
inline SimulationConfig lab_config() {
  SimulationConfig c;
  c.dt = 5e-3;
  c.model.E = 1e8;
  c.model.mu = 0.5;
  c.model.beta = 0.3;
  return c;
}

// Positions and velocities by particle id (independent of the memory order).
struct Snapshot {
  std::vector<Vec3> x, v, w;
};
inline Snapshot snapshot(const Simulation& s) {
  const ParticleSet& p = s.particles();
  Snapshot out;
  out.x.resize(p.size());
  out.v.resize(p.size());
  out.w.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.x[p.id[i]] = p.x[i];
    out.v[p.id[i]] = p.v[i];
    out.w[p.id[i]] = p.w[i];
  }
  return out;
}

// Bitwise equality of two snapshots (== on doubles; NaN never appears in a passing run).
inline bool identical(const Snapshot& a, const Snapshot& b) {
  return a.x == b.x && a.v == b.v && a.w == b.w;
}

}  // namespace granlab::engine::testing
