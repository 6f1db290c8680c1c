#include "io/packing.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/input_file.hpp"

namespace granlab::io {

Packing read_packing(const std::string& path) {
  std::istringstream in(read_input_file(path, "packing", 1u << 30));
  Packing p;
  std::string line;
  int lineno = 0;
  bool have_box = false;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    if (!have_box) {
      std::string extra;
      if (!(s >> p.box.x >> p.box.y >> p.box.z) || !(p.box.x > 0.0) || !(p.box.y > 0.0) ||
          !(p.box.z > 0.0) || (s >> extra))
        throw Error(fmt::format("{}:{}: expected the box lengths 'Lx Ly Lz' > 0 [m], got '{}'",
                                path, lineno, line));
      have_box = true;
      continue;
    }
    Vec3 c;
    double r = 0.0;
    std::string extra;
    if (!(s >> c.x >> c.y >> c.z >> r) || (s >> extra))
      throw Error(fmt::format("{}:{}: expected the four numbers 'x y z R' [m], got '{}'", path,
                              lineno, line));
    if (!(r > 0.0))
      throw Error(fmt::format("{}:{}: radius {} m must be > 0", path, lineno, r));
    for (int a = 0; a < 3; ++a)
      if (!(c[a] >= 0.0 && c[a] < p.box[a]))
        throw Error(fmt::format("{}:{}: centre coordinate {} = {} m lies outside [0, {})", path,
                                lineno, "xyz"[a], c[a], p.box[a]));
    p.centre.push_back(c);
    p.radius.push_back(r);
  }
  if (!have_box) throw Error(fmt::format("{}: empty packing file (no box line)", path));
  if (p.centre.empty())
    throw Error(fmt::format("{}: the packing holds no spheres (a box line and no 'x y z R' line)", path));
  return p;
}

}  // namespace granlab::io
