#pragma once
// Mechanical coordination number (docs/measurements.md, "Coordination number"; Thornton 2000):
//   CN = (2C − N1) / (N − N0 − N1)
// over particle–particle contacts, C contacts, N particles, N0 and N1 the particles with 0 and
// 1 contact. It equals the mean number of contacts of the particles that have at least two
// (their contacts with 1-contact particles included): Σ_{deg>=2} deg = 2C − N1. The rattlers
// are removed once, not iteratively.

#include <cstddef>
#include <span>

#include "measurements/measured_contact.hpp"

namespace granlab::measurements {

struct Coordination {
  std::size_t contacts = 0;         // C
  std::size_t particles = 0;        // N
  std::size_t no_contact = 0;       // N0
  std::size_t one_contact = 0;      // N1
  double mechanical = 0.0;          // CN = (2C − N1)/(N − N0 − N1); 0 if no particle has >= 2
  double geometric = 0.0;           // 2C / N (all particles), for reference
};

// `contacts` are particle–particle contacts between particles 0 … particle_count−1. Throws
// granlab::Error if an index is out of range or i == j.
Coordination coordination(std::span<const MeasuredContact> contacts, std::size_t particle_count);

}  // namespace granlab::measurements
