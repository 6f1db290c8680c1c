#pragma once
// Test helpers: contact motions in a fixed frame with n = +z (no rotation of the frame).

#include "contact/law.hpp"
#include "contact/motion.hpp"
#include "contact/params.hpp"

namespace granlab::contact::testing {

inline ContactMotion frame_motion(double u_n, double du_n, Vec3 du_s, Vec3 dtheta,
                                  double dt = 1e-2, double r = 1e-4) {
  ContactMotion m;
  m.n = Vec3{0, 0, 1};
  m.u_n = u_n;
  m.du_n = du_n;
  m.du_s = du_s;
  m.dtheta = dtheta;
  m.arm_i = r - 0.5 * u_n;
  m.arm_j = r - 0.5 * u_n;
  m.dt = dt;
  return m;
}

inline ModelParams paper_model(double beta = 0.3) {
  ModelParams m;
  m.beta = beta;
  return m;
}

}  // namespace granlab::contact::testing
