#pragma once
// The six rigid planar walls of a box (x−, x+, y−, y+, z−, z+). A wall is a plane normal to
// one axis; it translates along that axis only. Each is fixed, moved at a prescribed velocity,
// or servo-controlled to a target normal stress (servo.hpp).

#include <array>
#include <cstdint>
#include <string_view>

#include "core/vec3.hpp"

namespace granlab::walls {

enum class WallId : int { x_lo = 0, x_hi = 1, y_lo = 2, y_hi = 3, z_lo = 4, z_hi = 5 };
inline constexpr int kWallCount = 6;
inline constexpr int axis_of(WallId w) { return static_cast<int>(w) / 2; }
inline constexpr bool is_upper(WallId w) { return static_cast<int>(w) % 2 == 1; }
std::string_view wall_name(WallId w);  // "x-", "x+", ...

enum class WallMode : std::int32_t { fixed, velocity, servo };

// PFC-style servo settings (servo.hpp).
struct ServoSettings {
  double relaxation = 0.5;  // α_relax: fraction of the stress error removed per step [-]
  double max_speed = 0.0;   // speed cap [m/s]; 0 = engine default (0.01 r_min / Δt)
  // The stiffness k of the gain: false = Σ K_n of the wall's contacts (PFC; an upper bound of
  // the assembly's response, so the wall is slow where the assembly is loose); true = the
  // response measured over the last steps (Wall::response_stiffness), at most Σ K_n.
  bool measured_stiffness = false;
  std::uint8_t unused[7]{};  // padding made explicit (saved raw in checkpoints: no stray bytes)
};
static_assert(sizeof(ServoSettings) == 2 * 8 + 1 + 7, "ServoSettings has hidden padding");

struct Wall {
  double position = 0.0;        // coordinate of the plane along its axis [m]
  double start_position = 0.0;  // position when the simulation was built [m]
  WallMode mode = WallMode::fixed;
  int contacts = 0;             // number of current contacts
  double velocity = 0.0;        // along +axis [m/s]; prescribed, or the servo's last output
  double target_stress = 0.0;   // servo target normal stress, compressive > 0 [Pa]
  ServoSettings servo;
  // Measured at the end of each step:
  Vec3 force;                   // total force this wall exerts on the particles [N]
  double contact_stiffness = 0.0;  // Σ K_n of its current contacts [N/m]
  // Secant stiffness of the assembly's response to the wall's moves: the change of its normal
  // force per unit inward displacement, taken at once when it rises and relaxed by a tenth
  // per step when it falls (≥ 0) [N/m].
  double response_stiffness = 0.0;
  double work = 0.0;            // boundary work done on the particles, Σ F·Δu (trapezoidal) [J]
  bool enabled = true;          // a disabled wall has no contacts (open side)
  std::uint8_t unused[7]{};     // padding made explicit (saved raw in checkpoints)

  double displacement() const { return position - start_position; }  // [m]
};
static_assert(sizeof(Wall) == 7 * 8 + 4 + 4 + sizeof(ServoSettings) + sizeof(Vec3) + 1 + 7,
              "Wall has hidden padding");

// Unit normal of a wall pointing into the box (towards the particles).
inline Vec3 inward_normal(WallId w) {
  Vec3 n;
  n[axis_of(w)] = is_upper(w) ? -1.0 : 1.0;
  return n;
}

// Distance [m] from a sphere centre x to the plane of wall w at `position`, counted positive
// into the box; a sphere of radius r overlaps the wall by u_n = r − distance.
inline double centre_distance(WallId w, double position, const Vec3& x) {
  const int a = axis_of(w);
  return (x[a] - position) * inward_normal(w)[a];
}

// Normal stress the particles exert on a wall, compressive > 0 [Pa]: the normal component of
// the force the wall exerts on the particles (it points inward when they push) over its area.
inline double normal_stress(WallId w, const Wall& wall, double area) {
  return area > 0.0 ? dot(wall.force, inward_normal(w)) / area : 0.0;
}

}  // namespace granlab::walls
