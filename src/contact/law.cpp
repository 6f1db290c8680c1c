#include "contact/law.hpp"


namespace granlab::contact {

ElasticEnergy elastic_energy(const ContactParams& p, const ContactState& s, double u_n) {
  ElasticEnergy e;
  e.E_n = 0.5 * p.K_n * u_n * u_n;  // F_n²/(2K_n) with F_n = K_n u_n
  if (p.K_s > 0.0) e.E_s = 0.5 * norm2(s.F_s) / p.K_s;
  if (p.K_r > 0.0) e.E_r = 0.5 * norm2(s.M_r) / p.K_r;
  if (p.K_t > 0.0) e.E_t = 0.5 * s.M_t * s.M_t / p.K_t;
  return e;
}

}  // namespace granlab::contact
