#include "walls/wall.hpp"

namespace granlab::walls {

std::string_view wall_name(WallId w) {
  static constexpr std::array<std::string_view, kWallCount> names{"x-", "x+", "y-",
                                                                  "y+", "z-", "z+"};
  return names[static_cast<int>(w)];
}

}  // namespace granlab::walls
