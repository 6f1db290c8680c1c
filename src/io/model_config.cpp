#include "io/model_config.hpp"

namespace granlab::io {

contact::ModelParams read_model(TomlSection& t, const contact::ModelParams& d) {
  contact::ModelParams m;
  m.E = t.number("E", d.E, positive());
  m.xi = t.number("xi", d.xi, positive());
  m.mu = t.number("mu", d.mu, non_negative());
  m.beta = t.number("beta", d.beta, non_negative());
  m.zeta_c = t.number("zeta_c", d.zeta_c, non_negative());
  m.rolling = t.boolean("rolling", d.rolling);
  m.twisting = t.boolean("twisting", d.twisting);
  m.equal_stiffness = t.boolean("equal_stiffness", d.equal_stiffness);
  m.c_n = t.number("c_n", d.c_n, non_negative());
  m.c_s = t.number("c_s", d.c_s, non_negative());
  t.finish();
  return m;
}

contact::WallModel read_wall_model(TomlSection& t, const contact::WallModel& d) {
  contact::WallModel w;
  w.K_n = t.number("K_n", d.K_n, non_negative());
  w.mu = t.number("mu", d.mu, non_negative());
  w.rolling = t.boolean("rolling", d.rolling);
  w.twisting = t.boolean("twisting", d.twisting);
  t.finish();
  return w;
}

}  // namespace granlab::io
