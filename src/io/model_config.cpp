#include "io/model_config.hpp"

namespace granlab::io {

contact::ModelParams read_model(TomlSection& t, const contact::ModelParams& d) {
  contact::ModelParams m;
  m.E = t.number("E", d.E, positive(), {"Pa", "particle modulus; K_n = 2 r̄ E (Table 1)"});
  m.xi = t.number("xi", d.xi, positive(), {"-", "stiffness ratio K_n / K_s"});
  m.mu = t.number("mu", d.mu, non_negative(), {"-", "inter-particle friction coefficient"});
  m.beta = t.number("beta", d.beta, non_negative(),
                    {"-", "shape parameter: contact-disc radius R = beta r̄ (Eq. 34)"});
  m.zeta_c = t.number("zeta_c", d.zeta_c, non_negative(),
                      {"-", "local crushing parameter: rolling cap zeta_c F_n R / 4"});
  m.rolling = t.boolean("rolling", d.rolling, {"", "rolling resistance on"});
  m.twisting = t.boolean("twisting", d.twisting, {"", "twisting resistance on"});
  m.equal_stiffness = t.boolean("equal_stiffness", d.equal_stiffness,
                                {"", "K_r = K_t = K_n R^2 / 4 (the paper's Fig. 19 variant)"});
  m.c_n = t.number("c_n", d.c_n, non_negative(), {"N s/m", "normal contact dashpot"});
  m.c_s = t.number("c_s", d.c_s, non_negative(), {"N s/m", "tangential contact dashpot"});
  t.finish();
  return m;
}

contact::WallModel read_wall_model(TomlSection& t, const contact::WallModel& d) {
  contact::WallModel w;
  w.K_n = t.number("K_n", d.K_n, non_negative(),
                   {"N/m", "wall normal stiffness; 0 = the sphere rule with r̄ = 2 r_i"});
  w.mu = t.number("mu", d.mu, non_negative(), {"-", "wall friction; 0 = frictionless walls"});
  w.rolling = t.boolean("rolling", d.rolling, {"", "rolling resistance at walls"});
  w.twisting = t.boolean("twisting", d.twisting, {"", "twisting resistance at walls (needs mu > 0)"});
  t.finish();
  return w;
}

}  // namespace granlab::io
