#pragma once
// What the pair pass reads of each particle, in two records laid out for its gathers
// (pair_pass.hpp): the centre and the radius, 32 bytes on one cache line, and the velocity and
// the spin, 48 bytes on one line or two — where the particle arrays hold them in four arrays,
// on three to six lines. Copies of the particle arrays, with their bits: the first half-kick
// writes them after its drift (Simulation::integrate_first_half), and any other evaluation
// takes them afresh from the arrays. Not part of the state.

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace granlab::engine {

struct alignas(32) PositionRadius {
  Vec3 x;    // centre [m]
  double r;  // radius [m]
  static constexpr int count = 4;  // doubles
  const double* values() const { return &x.x; }
  double* values() { return &x.x; }
};
struct alignas(16) VelocitySpin {
  Vec3 v;  // velocity [m/s]
  Vec3 w;  // angular velocity [rad/s]
  static constexpr int count = 6;  // doubles
  const double* values() const { return &v.x; }
  double* values() { return &v.x; }
};
static_assert(sizeof(PositionRadius) == 4 * sizeof(double) &&
                  sizeof(VelocitySpin) == 6 * sizeof(double),
              "the records are their doubles in a row");

// One record pair per particle.
struct PairInputs {
  std::vector<PositionRadius> xr;
  std::vector<VelocitySpin> vw;
  void resize(std::size_t n) {
    xr.resize(n);
    vw.resize(n);
  }
  void set(std::size_t s, const Vec3& x, double r, const Vec3& v, const Vec3& w) {
    xr[s] = {x, r};
    vw[s] = {v, w};
  }
  // All of them from the particle arrays.
  void assign(std::span<const Vec3> x, std::span<const double> r, std::span<const Vec3> v,
              std::span<const Vec3> w) {
    resize(x.size());
    for (std::size_t p = 0; p < x.size(); ++p) set(p, x[p], r[p], v[p], w[p]);
  }
};

}  // namespace granlab::engine
