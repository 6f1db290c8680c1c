#include "analysis/shear_band.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "measurements/measurement_sphere.hpp"

namespace granlab::analysis {

bool fit_displacement_gradient(const std::vector<Vec3>& x, const std::vector<Vec3>& u,
                               double G[3][3]) {
  const std::size_t n = x.size();
  if (n < 4 || u.size() != n) return false;
  Vec3 xm, um;
  for (std::size_t k = 0; k < n; ++k) {
    xm += x[k];
    um += u[k];
  }
  xm /= static_cast<double>(n);
  um /= static_cast<double>(n);
  double C[3][3] = {}, S[3][3] = {};  // C = Σ dx dxᵀ, S = Σ du dxᵀ
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 dx = x[k] - xm, du = u[k] - um;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        C[i][j] += dx[i] * dx[j];
        S[i][j] += du[i] * dx[j];
      }
  }
  // C⁻¹ by cofactors
  const double det = C[0][0] * (C[1][1] * C[2][2] - C[1][2] * C[2][1]) -
                     C[0][1] * (C[1][0] * C[2][2] - C[1][2] * C[2][0]) +
                     C[0][2] * (C[1][0] * C[2][1] - C[1][1] * C[2][0]);
  const double scale = (C[0][0] + C[1][1] + C[2][2]) / 3.0;
  if (!(std::abs(det) > 1e-9 * scale * scale * scale)) return false;
  double inv[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (C[i1][j1] * C[i2][j2] - C[i1][j2] * C[i2][j1]) / det;
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      G[i][j] = 0.0;
      for (int k = 0; k < 3; ++k) G[i][j] += S[i][k] * inv[k][j];
    }
  return true;
}

double deviatoric_strain(const double G[3][3]) {
  double e[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e[i][j] = 0.5 * (G[i][j] + G[j][i]);
  const double tr = (e[0][0] + e[1][1] + e[2][2]) / 3.0;
  for (int i = 0; i < 3; ++i) e[i][i] -= tr;
  double s = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += e[i][j] * e[i][j];
  return std::sqrt(2.0 / 3.0 * s);
}

namespace {

std::vector<double> grid_axis(double lo, double hi, double margin, double spacing) {
  std::vector<double> c;
  const double a = lo + margin, b = hi - margin;
  if (b < a) return c;
  const int n = static_cast<int>(std::floor((b - a) / spacing)) + 1;
  const double start = 0.5 * (a + b) - 0.5 * (n - 1) * spacing;  // centred on the sample
  for (int k = 0; k < n; ++k) c.push_back(start + k * spacing);
  return c;
}

double pooled_void_ratio(const std::vector<BandSphere>& s, int which) {
  double v = 0.0, solid = 0.0;
  for (const auto& b : s) {
    if ((which == 1 && !b.in_band) || (which == 0 && b.in_band)) continue;
    v += b.volume_m3;
    solid += b.solid_m3;
  }
  return solid > 0.0 ? (v - solid) / solid : std::nan("");
}

}  // namespace

BandResult detect_shear_band(const std::vector<Particle>& particles, const BandOptions& opt) {
  BandResult res;
  if (particles.empty()) return res;
  std::vector<Vec3> pos;
  std::vector<double> radii;
  double d_mean = 0.0;
  for (const auto& p : particles) {
    pos.push_back(p.x);
    radii.push_back(p.radius_m);
    d_mean += 2.0 * p.radius_m;
  }
  d_mean /= static_cast<double>(particles.size());
  const double R = opt.sphere_radius_diameters * d_mean;
  res.radius_m = R;
  const Extent ext = particle_extent(particles);
  const double margin = R + d_mean, spacing = opt.spacing_radii * R;
  const auto gx = grid_axis(ext.lo.x, ext.hi.x, margin, spacing);
  const auto gy = grid_axis(ext.lo.y, ext.hi.y, margin, spacing);
  const auto gz = grid_axis(ext.lo.z, ext.hi.z, margin, spacing);
  for (double z : gz)
    for (double y : gy)
      for (double x : gx) {
        BandSphere s;
        s.centre = {x, y, z};
        const auto v = measurements::sphere_void_ratio(s.centre, R, pos, radii);
        s.void_ratio = v.void_ratio;
        s.solid_m3 = v.solid_volume_m3;
        s.volume_m3 = v.sphere_volume_m3;
        std::vector<Vec3> xin, uin;
        for (const auto& p : particles)
          if (norm2(p.x - s.centre) < R * R) {
            xin.push_back(p.x);
            uin.push_back(p.u);
          }
        s.particles = xin.size();
        double G[3][3];
        s.dev_strain = (xin.size() >= opt.min_particles && fit_displacement_gradient(xin, uin, G))
                           ? deviatoric_strain(G)
                           : std::nan("");
        res.spheres.push_back(s);
      }
  std::vector<double> strains;
  for (const auto& s : res.spheres)
    if (std::isfinite(s.dev_strain)) strains.push_back(s.dev_strain);
  if (strains.empty()) return res;
  std::sort(strains.begin(), strains.end(), std::greater<>());
  const std::size_t n_band = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(opt.top_fraction * static_cast<double>(strains.size()))));
  const double threshold = strains[std::min(n_band, strains.size()) - 1];
  if (!(threshold > 0.0)) return res;
  double in_sum = 0.0, out_sum = 0.0, cx = 0.0, cz = 0.0;
  std::size_t in_n = 0, out_n = 0;
  for (auto& s : res.spheres) {
    if (!std::isfinite(s.dev_strain)) continue;
    s.in_band = s.dev_strain >= threshold;
    if (s.in_band) {
      in_sum += s.dev_strain;
      ++in_n;
      cx += s.centre.x;
      cz += s.centre.z;
    } else {
      out_sum += s.dev_strain;
      ++out_n;
    }
  }
  cx /= static_cast<double>(in_n);
  cz /= static_cast<double>(in_n);
  double sxx = 0.0, szz = 0.0, sxz = 0.0;
  for (const auto& s : res.spheres) {
    if (!s.in_band) continue;
    const double dx = s.centre.x - cx, dz = s.centre.z - cz;
    sxx += dx * dx;
    szz += dz * dz;
    sxz += dx * dz;
  }
  double angle = 0.5 * std::atan2(2.0 * sxz, sxx - szz) * 180.0 / std::numbers::pi;
  if (angle < 0.0) angle += 180.0;
  res.inclination_deg = angle;
  res.centre_x_m = cx;
  res.centre_z_m = cz;
  res.e_band = pooled_void_ratio(res.spheres, 1);
  res.e_outside = pooled_void_ratio(res.spheres, 0);
  res.e_all = pooled_void_ratio(res.spheres, 2);
  const double out_mean = out_n ? out_sum / static_cast<double>(out_n) : std::nan("");
  res.localisation = (in_sum / static_cast<double>(in_n)) / out_mean;
  res.valid = true;
  return res;
}

}  // namespace granlab::analysis
