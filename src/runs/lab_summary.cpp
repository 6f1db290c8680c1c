#include "runs/lab_summary.hpp"

#include <cmath>

#include "measurements/strength.hpp"

namespace granlab::runs {

using namespace granlab::lab;

// The identification of a run (the start of summary.json), for campaigns and figures.
io::RunSummary describe(const LabConfig& cfg) {
  io::RunSummary s;
  s.title = cfg.title;
  s.test = cfg.shear.test;
  s.sample = cfg.preparation.sample;
  s.e_ini_target = cfg.preparation.void_ratios.back();
  s.beta = cfg.model.beta;
  s.zeta_c = cfg.model.zeta_c;
  s.mu = cfg.model.mu;
  s.rolling = cfg.model.rolling;
  s.twisting = cfg.model.twisting;
  s.equal_stiffness = cfg.model.equal_stiffness;
  s.sigma3 = cfg.isotropic.sigma3;
  s.strain_rate = cfg.shear.strain_rate;
  s.seed = cfg.seed;
  return s;
}

namespace {

io::StageSummary stage_summary(const StageReport& r) {
  io::StageSummary o;
  o.name = r.name;
  o.steps = r.steps;
  o.wall_clock_s = r.wall_seconds;
  o.converged = r.converged;
  if (!r.ended.empty()) o.ended = r.ended;
  if (!r.criteria.empty()) o.criteria = r.criteria;
  if (!r.compaction_ended.empty()) {
    o.compaction_steps = r.compaction_steps;
    o.compaction_ended = r.compaction_ended;
  }
  o.detail = r.detail;
  return o;
}

}  // namespace

std::vector<io::StageSummary> stage_summaries(const std::vector<StageReport>& reports) {
  std::vector<io::StageSummary> out;
  for (const auto& r : reports) out.push_back(stage_summary(r));
  return out;
}

io::UniformitySummary uniformity_summary(const measurements::UniformityCheck& u) {
  io::UniformitySummary o;
  o.radius_m = u.radius_m;
  o.particles_per_sphere = u.particles_per_sphere;
  o.void_ratios = u.void_ratios;
  o.mean_void_ratio = u.mean_void_ratio;
  o.max_relative_deviation = u.max_relative_deviation;
  o.pass = u.pass;
  return o;
}

// The results of shearing (docs/outputs.md, "summary.json"), from the shear rows and the state
// measured just before shearing.
void add_shear_results(io::RunSummary& sum, const ShearSeries& shear,
                       const SampleState& before_shear, double e_target) {
  sum.e_before_shear = before_shear.void_ratio;
  sum.e_before_shear_deviation = before_shear.void_ratio - e_target;
  sum.p_before_shear = before_shear.stress.p;
  const auto st = measurements::strength(shear.eps_1, shear.phi);
  sum.peak_phi_deg = st.peak_phi_deg;
  sum.strain_at_peak = st.strain_at_peak;
  sum.residual_phi_deg = st.residual_phi_deg;
  double q_max = 0.0;
  for (double v : shear.q) q_max = std::max(q_max, v);
  sum.q_peak = q_max;
  sum.q_cs = measurements::final_window_mean(shear.eps_1, shear.q);
  sum.p_cs = measurements::final_window_mean(shear.eps_1, shear.p);
  sum.e_cs = measurements::final_window_mean(shear.eps_1, shear.e);
  sum.CN_cs = measurements::final_window_mean(shear.eps_1, shear.cn);
  const SampleState& L = shear.last;
  const double W = L.W;
  auto share = [&](double x) { return W != 0.0 ? x / W : std::nan(""); };
  sum.share_D_s = share(L.D_s);
  sum.share_D_r = share(L.D_r);
  sum.share_D_t = share(L.D_t);
  sum.share_D_damp = share(L.D_damp);
  sum.share_D_visc = share(L.D_visc);
  sum.share_elastic = share(L.E_n + L.E_s + L.E_r + L.E_t - (before_shear.E_n +
                            before_shear.E_s + before_shear.E_r + before_shear.E_t));
  auto max_of = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v)
      if (std::isfinite(x)) m = std::max(m, x);
    return m;
  };
  double i_min = INFINITY, i_max = 0.0;
  for (double x : shear.inertial)
    if (std::isfinite(x)) {
      i_min = std::min(i_min, x);
      i_max = std::max(i_max, x);
    }
  sum.max_balance_error = max_of(shear.balance);
  sum.max_servo_error = max_of(shear.servo);
  sum.inertial_number_min = i_min;
  sum.inertial_number_max = i_max;
}

}  // namespace granlab::runs
