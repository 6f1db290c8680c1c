#pragma once
// Shear-band void ratio of a sample (docs/figures.md, "Shear band"; paper Fig. 12), from one
// particle snapshot.
//
// 1. Measurement spheres of radius R = `sphere_radius_diameters` × mean diameter on a regular
//    grid of spacing `spacing_radii` × R, every sphere at least one mean diameter inside the
//    particle extent (the wall zones are left out).
// 2. In each sphere, the local displacement gradient G is the least-squares fit
//    u_k − ū = G (x_k − x̄) over the particles whose centres are inside (≥ 6 particles);
//    ε = (G + Gᵀ)/2, and the local deviatoric strain is ε_q = sqrt(2/3 ε′:ε′), ε′ = ε − tr ε/3.
// 3. The band is the spheres with ε_q in the top `top_fraction` (and ε_q > 0). Its void ratio
//    is Σ(V_sphere − V_solid)/Σ V_solid over the band spheres (sphere_void_ratio, exact
//    intersection volumes); likewise outside the band and over all spheres.
// 4. The band's line in the x–z plane: the principal axis of the band sphere centres projected
//    on x–z (the band is taken to contain the y direction, as in PSC where ε2 = 0).
//    `localisation` = mean ε_q in the band / mean ε_q outside (≈ 1 for uniform deformation).

#include <cstddef>
#include <vector>

#include "analysis/particles.hpp"
#include "core/vec3.hpp"

namespace granlab::analysis {

struct BandOptions {
  double sphere_radius_diameters = 2.5;  // R / mean diameter
  double spacing_radii = 1.0;            // grid spacing / R
  double top_fraction = 0.2;             // share of the spheres that form the band
  std::size_t min_particles = 6;         // particles needed for the gradient fit
};

struct BandSphere {
  Vec3 centre;               // [m]
  double void_ratio = 0.0;   // [-]
  double solid_m3 = 0.0;     // solid volume inside [m³]
  double volume_m3 = 0.0;    // sphere volume [m³]
  double dev_strain = 0.0;   // ε_q [-] (NaN when too few particles for the fit)
  std::size_t particles = 0; // centres inside
  bool in_band = false;
};

struct BandResult {
  bool valid = false;         // false: no sphere fits in the sample, or no strain
  double radius_m = 0.0;      // measurement sphere radius [m]
  std::vector<BandSphere> spheres;
  double e_band = 0.0, e_outside = 0.0, e_all = 0.0;  // void ratios [-]
  double localisation = 0.0;  // mean ε_q in / out
  double inclination_deg = 0.0;  // angle of the band line from the +x axis in x–z, [0°, 180°)
  double centre_x_m = 0.0, centre_z_m = 0.0;  // a point of the band line (centroid) [m]
};

BandResult detect_shear_band(const std::vector<Particle>& particles, const BandOptions& options = {});

// The 3×3 least-squares displacement gradient of points (x, u) about their centroids; returns
// false if fewer than 4 points or the positions are (nearly) coplanar.
bool fit_displacement_gradient(const std::vector<Vec3>& x, const std::vector<Vec3>& u,
                               double G[3][3]);
// ε_q = sqrt(2/3 ε′:ε′) of the symmetric part of G.
double deviatoric_strain(const double G[3][3]);

}  // namespace granlab::analysis
