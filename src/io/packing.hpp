#pragma once
// Reader of the benchmark packing files (docs/benchmark.md, "The packing file"): plain text, SI,
//   line 1: Lx Ly Lz          the periodic box [0,Lx) × [0,Ly) × [0,Lz) [m]
//   then:   x y z R            one sphere per line: centre [m] and radius [m]
// Blank lines and lines starting with '#' are skipped.

#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace granlab::io {

struct Packing {
  Vec3 box;                     // box lengths Lx, Ly, Lz [m]
  std::vector<Vec3> centre;     // [m]
  std::vector<double> radius;   // [m]
};

// Throws granlab::Error naming the file and line of any malformed or out-of-range entry.
Packing read_packing(const std::string& path);

}  // namespace granlab::io
