#pragma once
// Numbers in user-facing messages: "%g" with 6 significant digits ("0.00016", "2.5e+07").

#include <sstream>
#include <string>

namespace granlab {

inline std::string format_g(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace granlab
