#pragma once
// Particle snapshots of a run (snapshots/particles_NNN.csv: id,x,y,z,radius,layer,ux,uy,uz,
// contacts,sliding_contacts; positions, radii and displacements since the start of shearing in
// m), the snapshot strains (snapshots.pvd "timestep" = ε1), and the vertical x–z section of
// Figs. 10 and 13.

#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace granlab::analysis {

struct Particle {
  long id = 0;
  Vec3 x;              // centre [m]
  double radius_m = 0.0;
  int layer = 0;       // UCM layer index
  Vec3 u;              // displacement since the start of shearing [m]
};

std::vector<Particle> read_particles(const std::string& path);

struct Snapshot {
  double eps_1 = 0.0;  // axial strain at the snapshot [-]
  std::string csv;     // path of particles_NNN.csv
};
// The particle CSVs of a run folder in snapshot order, with their strains from snapshots.pvd
// (NaN when the .pvd is missing). Only snapshots whose CSV exists are listed.
std::vector<Snapshot> list_snapshots(const std::string& run_dir);

// Axis-aligned extent of the particles (min of x − r, max of x + r) [m]: the box estimate
// used when the wall positions are not at hand.
struct Extent {
  Vec3 lo, hi;
};
Extent particle_extent(const std::vector<Particle>& particles);

// The particles with their displacements made non-affine: u − (A x + b), with the affine field
// (A, b) the least-squares fit of u over all particles. A uniform deformation (CTC) leaves
// little; a shear band (PSC) shows as the jump between two blocks (Fig. 13).
std::vector<Particle> non_affine(std::vector<Particle> particles);

// Circles cut by the plane y = y_plane_m from the spheres it crosses (Figs. 10, 13).
struct SectionCircle {
  long id = 0;
  double x_m = 0.0, z_m = 0.0;  // centre in the plane [m]
  double r_m = 0.0;             // radius of the cut circle, sqrt(r² − (y − y_plane)²) [m]
  int layer = 0;
  double displacement_m = 0.0;  // |u| [m]
};
std::vector<SectionCircle> vertical_section(const std::vector<Particle>& particles,
                                            double y_plane_m);

}  // namespace granlab::analysis
