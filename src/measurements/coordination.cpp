#include "measurements/coordination.hpp"

#include <string>
#include <vector>

#include "core/error.hpp"

namespace granlab::measurements {

Coordination coordination(std::span<const MeasuredContact> contacts, std::size_t particle_count) {
  std::vector<std::size_t> degree(particle_count, 0);
  for (const MeasuredContact& c : contacts) {
    if (c.i >= particle_count || c.j >= particle_count || c.i == c.j) {
      throw Error("coordination: contact (" + std::to_string(c.i) + ", " + std::to_string(c.j) +
                  ") must join two different particles of 0.." +
                  std::to_string(particle_count) + "-1");
    }
    ++degree[c.i];
    ++degree[c.j];
  }
  Coordination cn;
  cn.contacts = contacts.size();
  cn.particles = particle_count;
  for (std::size_t d : degree) {
    if (d == 0) ++cn.no_contact;
    if (d == 1) ++cn.one_contact;
  }
  // CN = (2C − N1)/(N − N0 − N1)
  const std::size_t active = particle_count - cn.no_contact - cn.one_contact;
  if (active > 0) {
    cn.mechanical = static_cast<double>(2 * cn.contacts - cn.one_contact) /
                    static_cast<double>(active);
  }
  if (particle_count > 0) {
    cn.geometric = 2.0 * static_cast<double>(cn.contacts) / static_cast<double>(particle_count);
  }
  return cn;
}

}  // namespace granlab::measurements
