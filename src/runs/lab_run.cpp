#include "runs/lab_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <memory>

#include "core/error.hpp"
#include "io/history_csv.hpp"
#include "io/input_file.hpp"
#include "io/run_summary.hpp"
#include "io/stage_names.hpp"
#include "core/atomic_file.hpp"
#include "io/vtu_writer.hpp"
#include "lab/preparation.hpp"
#include "lab/psd.hpp"
#include "lab/stages.hpp"
#include "measurements/fabric.hpp"
#include "measurements/measurement_sphere.hpp"
#include "measurements/strength.hpp"
#include "measurements/void_ratio.hpp"
#include "runs/history_columns.hpp"
#include "runs/progress.hpp"
#include "runs/run_record.hpp"
#include "runs/saved_state.hpp"

namespace granlab::runs {

using namespace granlab::lab;  // the lab's configs, sessions and stages

namespace fs = std::filesystem;
namespace stage_names = io::stage_names;
using io::ColumnKind;

namespace {

std::vector<io::Column> fabric_columns() {
  std::vector<io::Column> c{{"step", ColumnKind::integer}, "eps_1", {"plane", ColumnKind::text},
                            {"set", ColumnKind::text}, {"contacts", ColumnKind::integer}};
  for (std::size_t b = 0; b < measurements::kFabricBins; ++b)
    c.emplace_back(fmt::format("bin{:02}", b));
  return c;
}

// The contact-normal roses (docs/measurements.md, "Fabric") of the current state, 8 rows: x–z
// and x–y planes × all, sliding, rolling, twisting; contacts within 2 d_max of a wall left out.
void write_fabric_rows(io::HistoryWriter& out, const engine::Simulation& sim, double eps_1) {
  const auto& r = sim.particles().radius;
  const double d_max = 2.0 * *std::max_element(r.begin(), r.end());
  measurements::FabricOptions opt;
  opt.wall_exclusion_m = 2.0 * d_max;
  const auto fab = measurements::contact_fabric(contact_views(sim), wall_box(sim), opt);
  auto put = [&](const char* plane, const measurements::Rose& rose) {
    const std::pair<const char*, const std::array<double, measurements::kFabricBins>*> sets[] = {
        {"all", &rose.all}, {"sliding", &rose.sliding}, {"rolling", &rose.rolling},
        {"twisting", &rose.twisting}};
    for (const auto& [name, bins] : sets) {
      std::vector<io::Cell> row{sim.step_count(), eps_1, plane, name,
                                static_cast<long>(rose.contacts)};
      for (double v : *bins) row.emplace_back(v);
      out.row(row);
    }
  };
  put("xz", fab.xz);
  put("xy", fab.xy);
}

// psd.csv: the generated assembly's % finer by weight (Fig. 9) beside the prescribed curve.
void write_psd(const fs::path& file, const engine::Simulation& sim, const Psd& psd) {
  std::vector<double> d;
  for (double r : sim.particles().radius) d.push_back(2.0 * r);
  const double lo = *std::min_element(d.begin(), d.end());
  const double hi = *std::max_element(d.begin(), d.end());
  std::vector<double> sieves;
  for (int k = 0; k <= 50; ++k) sieves.push_back(lo + (hi - lo) * k / 50.0);
  const auto curve = percent_finer_curve(d, sieves);
  const auto g = gradation(d);
  std::string text = fmt::format("# D10 = {:.6g} m, D50 = {:.6g} m, D60 = {:.6g} m, Cu = {:.4f}\n",
                                 g.d10_m, g.d50_m, g.d60_m, g.cu);
  text += "diameter_m,percent_finer,percent_finer_prescribed\n";
  for (const auto& row : curve)
    text += fmt::format("{:.10g},{:.10g},{:.10g}\n", row.diameter_m, row.percent_finer,
                        psd_percent_finer(psd, row.diameter_m));
  write_file_atomic(file.string(), text);
}

void write_snapshot(const fs::path& dir, int index, double strain, const engine::Simulation& sim,
                    const std::map<engine::ParticleId, Vec3>& start, io::PvdCollection& pvd) {
  const auto& P = sim.particles();
  const std::size_t n = P.size();
  std::vector<Vec3> disp(n);
  std::vector<int> contacts(n, 0), sliding(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    auto it = start.find(P.id[k]);
    disp[k] = it == start.end() ? Vec3{} : P.x[k] - it->second;
  }
  sim.for_each_contact([&](const engine::ContactView& c) {
    ++contacts[c.index_i];
    if (c.sliding) ++sliding[c.index_i];
    if (!c.is_wall) {
      ++contacts[c.index_j];
      if (c.sliding) ++sliding[c.index_j];
    }
  });
  io::ParticleSnapshot s;
  s.position_m = P.x;
  s.velocity_m_s = P.v;
  s.displacement_m = disp;
  s.radius_m = P.radius;
  s.layer = P.layer;
  s.contacts = contacts;
  s.sliding_contacts = sliding;
  s.id = P.id;
  const std::string name = fmt::format("particles_{:03}.vtu", index);
  io::write_vtu((dir / name).string(), s);
  // The same as plain CSV, for the figure scripts (Figs. 10 and 13).
  std::string csv = "id,x,y,z,radius,layer,ux,uy,uz,contacts,sliding_contacts\n";
  for (std::size_t k = 0; k < n; ++k)
    csv += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g},{:.6g},{:.6g},{},{}\n", P.id[k],
                       P.x[k].x, P.x[k].y, P.x[k].z, P.radius[k], P.layer[k], disp[k].x,
                       disp[k].y, disp[k].z, contacts[k], sliding[k]);
  write_file_atomic((dir / fmt::format("particles_{:03}.csv", index)).string(), csv);
  pvd.add(strain, "snapshots/" + name);
  const std::string box_name = fmt::format("box_{:03}.vtu", index);
  const auto b = wall_box(sim);
  io::write_box_vtu((dir / box_name).string(), b.lo, b.hi);
  pvd.add(strain, "snapshots/" + box_name, 1);
}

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

// --force: the outputs of the run the folder held are removed before this one writes any, so a
// rerun that is stopped early never leaves the old summary, snapshots or warnings beside its own
// partial files. The summary goes first (the folder then no longer reads as a finished run);
// a state given as --from stays.
void clear_previous_run(const fs::path& d, const std::string& from_state) {
  std::error_code ec;
  const fs::path keep = from_state.empty() ? fs::path() : fs::weakly_canonical(from_state, ec);
  for (const char* f : {"summary.json", "warnings.txt", "snapshots.pvd", "history.csv", "fabric.csv",
                        "psd.csv", "fig_shear.png", "fig_energy.png", "fig_volumetric.png",
                        "prepared.state", "isotropic.state", kCheckpointFile,
                        kPreviousCheckpointFile}) {
    const fs::path p = d / f;
    if (!keep.empty() && fs::exists(p) && fs::weakly_canonical(p, ec) == keep) continue;
    fs::remove(p);
  }
  fs::remove_all(d / "snapshots");
}

void prepare_folder(const RunOptions& o) {
  if (o.out_dir.empty()) throw Error("run: no output folder given");
  const fs::path d(o.out_dir);
  if (fs::exists(d) && !fs::is_directory(d))
    throw Error(fmt::format("run: output folder {} exists and is not a folder", o.out_dir));
  if (fs::exists(d / "history.csv") && !o.force)
    throw Error(fmt::format("run: {} already holds a run (history.csv); choose another --out, "
                            "pass --force to overwrite it, or --resume {} to continue it",
                            o.out_dir, o.out_dir));
  if (o.force) clear_previous_run(d, o.from_state);
  fs::create_directories(d / "snapshots");
}

// Where a run starts: a fresh assembly, or a saved state (--from), checked against the config
// before anything is written (saved_state.hpp).
enum class Start { fresh, prepared, isotropic };

struct StartPoint {
  Start start = Start::fresh;
  Restart restart;  // with --from
};

StartPoint start_of(const RunOptions& opt, const LabConfig& cfg) {
  if (opt.from_state.empty()) return {};
  if (!fs::exists(opt.from_state))
    throw Error(fmt::format("--from {}: no such file", opt.from_state));
  Restart r = check_restart(opt.from_state, cfg);
  const Start start = r.stage == stage_names::prepared ? Start::prepared : Start::isotropic;
  return {start, std::move(r)};
}

// config.resolved.toml of a run: every key with the value in force.
std::string resolved_config_text(const LabConfig& cfg, const std::string& from_state) {
  return cfg.resolved.to_toml(
      "granlab: the resolved configuration of this run (every key, with the value in force)\n" +
      std::string(from_state.empty() ? "" : "started from " + from_state));
}

// The parts of a run, in order; a run starts at one (fresh: preparation; --from: after the
// state's stage; --resume: the checkpoint's) and goes to the end or to --stop-after.
enum class Part { preparation, vertical, isotropic, shear };

Part part_of(const std::string& stage) {
  if (stage == stage_names::vertical) return Part::vertical;
  if (stage == stage_names::isotropic) return Part::isotropic;
  if (stage == stage_names::shear) return Part::shear;
  return Part::preparation;  // the UCM layers
}

// One run into its folder: the session's observers write history.csv, fabric.csv, the
// snapshots and the progress line; the stages run in order; summary.json at the end. A
// checkpoint (run_record.hpp) is written at the session's checkpoint points; a run built from
// one continues where it stopped.
class LabRun {
 public:
  LabRun(const LabConfig& cfg, const RunOptions& opt, std::chrono::steady_clock::time_point t0);
  LabRun(const LabConfig& cfg, const RunOptions& opt, std::chrono::steady_clock::time_point t0,
         RunCheckpoint from);
  LabRun(const LabRun&) = delete;
  LabRun& operator=(const LabRun&) = delete;

  // From the start, or from a saved state (--from).
  void run(const StartPoint& start);
  // From the checkpoint the run was built from.
  void resume();

 private:
  void run_from(Part first);
  void observe();
  void on_row(const std::string& stage, const SampleState& st);
  std::string checkpoint();
  void restore(const Restart& restart);
  bool done_after(const std::string& stage);  // true: --stop-after that stage (summary written)
  void shear();
  void finish();
  void write_stage_summary();
  void write_summary();
  void write_warnings();
  double wall_clock_s() const {
    return wall_clock_before_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  const LabConfig& cfg_;
  const RunOptions& opt_;
  const std::chrono::steady_clock::time_point t0_;
  const fs::path dir_;
  std::string stop_after_, from_state_;  // of the run (the options, or its checkpoint's)
  double wall_clock_before_ = 0.0;       // the run's wall clock before it was resumed [s]
  io::HistoryWriter history_;
  io::HistoryWriter fabric_;
  ProgressLine progress_;
  LabSession s_;
  // Kept for the summary and the snapshots (and saved in each checkpoint).
  ShearSeries shear_;
  std::optional<SampleState> before_shear_;
  std::map<engine::ParticleId, Vec3> shear_start_;  // snapshot displacements count from here
  std::vector<double> snapshot_strains_;            // of the snapshots written
  io::PvdCollection pvd_;
  std::optional<measurements::UniformityCheck> uniformity_;
};

LabRun::LabRun(const LabConfig& cfg, const RunOptions& opt,
               std::chrono::steady_clock::time_point t0)
    : cfg_(cfg),
      opt_(opt),
      t0_(t0),
      dir_(opt.out_dir),
      stop_after_(opt.stop_after),
      from_state_(opt.from_state),
      history_((dir_ / "history.csv").string(), history_header(), opt.force),
      fabric_((dir_ / "fabric.csv").string(), fabric_columns(), opt.force),
      progress_(stderr, cfg.output.progress_seconds),
      s_(cfg) {
  observe();
}

LabRun::LabRun(const LabConfig& cfg, const RunOptions& opt,
               std::chrono::steady_clock::time_point t0, RunCheckpoint from)
    : cfg_(cfg),
      opt_(opt),
      t0_(t0),
      dir_(opt.out_dir),
      stop_after_(from.record.stop_after),
      from_state_(from.record.from_state),
      wall_clock_before_(from.record.wall_clock_s),
      history_((dir_ / "history.csv").string(), history_header(),
               io::HistoryWriter::ContinueAt{from.record.history_bytes, from.record.history_rows}),
      fabric_((dir_ / "fabric.csv").string(), fabric_columns(),
              io::HistoryWriter::ContinueAt{from.record.fabric_bytes, from.record.fabric_rows}),
      progress_(stderr, cfg.output.progress_seconds),
      s_(cfg) {
  RunRecord& r = from.record;
  const std::int64_t step = from.sim.step_count();
  s_.set_simulation(std::move(from.sim));
  s_.cursor = r.cursor;
  s_.cursor.resume = true;
  s_.reports = std::move(r.reports);
  s_.warnings = std::move(r.warnings);
  s_.reference = r.reference;
  s_.checkpoint_written(step, from.file);
  shear_ = std::move(r.shear);
  before_shear_ = r.before_shear;
  shear_start_ = std::move(r.shear_start);
  uniformity_ = std::move(r.uniformity);
  for (double strain : r.snapshot_strains) {
    const int index = static_cast<int>(snapshot_strains_.size());
    snapshot_strains_.push_back(strain);
    pvd_.add(strain, fmt::format("snapshots/particles_{:03}.vtu", index));
    pvd_.add(strain, fmt::format("snapshots/box_{:03}.vtu", index), 1);
  }
  observe();
}

void LabRun::observe() {
  s_.on_row = [this](const std::string& stage, const SampleState& st) { on_row(stage, st); };
  if (cfg_.output.snapshots) {
    s_.on_snapshot = [this](double strain, const engine::Simulation& sim) {
      const int index = static_cast<int>(snapshot_strains_.size());
      write_snapshot(dir_ / "snapshots", index, strain, sim, shear_start_, pvd_);
      snapshot_strains_.push_back(strain);
      pvd_.write((dir_ / "snapshots.pvd").string());
    };
  }
  if (opt_.progress) {
    s_.on_progress = [this](const std::string& stage, double f, const std::string& status) {
      progress_.update(stage, f, status, s_.sim().step_count());
    };
  }
  s_.on_warning = [this](const std::string& m) { progress_.message("granlab: warning: " + m); };
  s_.on_checkpoint = [this] { return checkpoint(); };
}

void LabRun::on_row(const std::string& stage, const SampleState& st) {
  history_.row(history_cells(stage, st));
  if (stage != stage_names::shear) return;
  if (shear_start_.empty())
    for (std::size_t k = 0; k < s_.sim().particles().size(); ++k)
      shear_start_[s_.sim().particles().id[k]] = s_.sim().particles().x[k];
  shear_.add(st);
  write_fabric_rows(fabric_, s_.sim(), st.strain.eps_1);
}

// The whole run as it is now, beside the engine state, in one checkpoint file.
std::string LabRun::checkpoint() {
  RunRecord r;
  r.config_toml = resolved_config_text(cfg_, from_state_);
  r.stop_after = stop_after_;
  r.from_state = from_state_;
  r.wall_clock_s = wall_clock_s();
  r.cursor = s_.cursor;
  r.cursor.seconds_before = s_.stage_seconds();
  r.reports = s_.reports;
  r.warnings = s_.warnings;
  r.reference = s_.reference;
  r.history_bytes = history_.bytes_written();
  r.history_rows = history_.rows_written();
  r.fabric_bytes = fabric_.bytes_written();
  r.fabric_rows = fabric_.rows_written();
  r.before_shear = before_shear_;
  r.shear = shear_;
  r.shear_start = shear_start_;
  r.snapshot_strains = snapshot_strains_;
  r.uniformity = uniformity_;
  return write_run_checkpoint(dir_.string(), s_.sim(), r);
}

void LabRun::run(const StartPoint& from) {
  if (from.start == Start::fresh) return run_from(Part::preparation);
  restore(from.restart);
  run_from(from.start == Start::prepared ? Part::isotropic : Part::shear);
}

void LabRun::resume() {
  progress_.message(fmt::format("granlab: resuming {} at step {} ({})", dir_.string(),
                                s_.sim().step_count(), s_.cursor.stage));
  run_from(part_of(s_.cursor.stage));
}

// The parts from `first` on. A part the cursor was restored in continues from it (the stage
// functions take their loop state from the cursor); the parts before it are done.
void LabRun::run_from(Part first) {
  if (first == Part::preparation) {
    const PreparationInputs inputs = preparation_inputs(cfg_);
    prepare_ucm(s_, inputs);
    write_psd(dir_ / "psd.csv", s_.sim(), cfg_.assembly.psd);
  }
  if (first <= Part::vertical) {
    vertical_stage(s_, preparation_inputs(cfg_));
    save_lab_state(s_.sim(), (dir_ / "prepared.state").string(), stage_names::prepared, cfg_);
    if (done_after(stage_names::prepared)) return;
  }
  if (first <= Part::isotropic) {
    if (!s_.resuming(stage_names::isotropic)) assign_test_model(s_);
    isotropic_stage(s_);
    save_lab_state(s_.sim(), (dir_ / "isotropic.state").string(), stage_names::isotropic, cfg_);
    const auto& P = s_.sim().particles();
    uniformity_ = measurements::uniformity_check(wall_box(s_.sim()), P.x, P.radius);
    if (!uniformity_->pass)
      s_.warn(fmt::format("uniformity check: void ratios of the {} measurement spheres deviate "
                          "up to {:.1f} % from their mean (allowed 10 %)",
                          uniformity_->void_ratios.size(),
                          100 * uniformity_->max_relative_deviation));
    if (done_after(stage_names::isotropic)) return;
  }
  shear();
}

// From a saved state: the stage and the inputs were checked (check_restart); a model that
// differs from an isotropic state's is assigned to every contact now, before the shear (the
// ledger's W_model books the change), and the summary's stages say so.
void LabRun::restore(const Restart& restart) {
  s_.set_simulation(engine::Simulation::restore(opt_.from_state));
  StageReport restored;
  restored.name = stage_names::restored;
  restored.ended = "at once";
  restored.detail = fmt::format("from the {} state {}", restart.stage, opt_.from_state);
  if (!restart.applied.empty())
    restored.detail += fmt::format("; the isotropic compression ran with the state's model, the "
                                   "shear with the config's ({})",
                                   fmt::join(restart.applied, ", "));
  s_.reports.push_back(restored);
  if (!restart.applied.empty()) assign_test_model(s_);
}

bool LabRun::done_after(const std::string& stage) {
  if (stop_after_ != stage) return false;
  progress_.finish();
  write_stage_summary();
  finish();
  return true;
}

void LabRun::shear() {
  const double e_target = cfg_.preparation.void_ratios.back();  // e_ini_target of summary.json
  if (!s_.resuming(stage_names::shear)) {
    before_shear_ = measure(s_.sim(), ShearReference{wall_box(s_.sim()), 0, 0, 0});
    if (auto w = void_ratio_warning(before_shear_->void_ratio, e_target)) s_.warn(*w);
  }
  shear_stage(s_);
  progress_.finish();
  history_.close();
  fabric_.close();
  write_summary();
  write_warnings();
  finish();
}

// The run is complete (its summary written): its checkpoints are of no more use.
void LabRun::finish() {
  for (const char* f : {kCheckpointFile, kPreviousCheckpointFile}) fs::remove(dir_ / f);
}

// summary.json of a run stopped after preparation or isotropic compression.
void LabRun::write_stage_summary() {
  io::RunSummary sum = describe(cfg_);
  sum.stopped_after = s_.reports.empty() ? std::string("") : s_.reports.back().name;
  sum.n_particles = static_cast<std::int64_t>(s_.sim().particles().size());
  sum.steps = s_.sim().step_count();
  sum.stages = stage_summaries(s_.reports);
  sum.warnings = static_cast<std::int64_t>(s_.warnings.size());
  io::write_run_summary((dir_ / "summary.json").string(), sum);
}

// summary.json of a sheared run (docs/outputs.md).
void LabRun::write_summary() {
  io::RunSummary sum = describe(cfg_);
  sum.n_particles = static_cast<std::int64_t>(s_.sim().particles().size());
  add_shear_results(sum, shear_, *before_shear_, cfg_.preparation.void_ratios.back());
  sum.wall_clock_s = wall_clock_s();
  sum.steps = s_.sim().step_count();
  sum.stages = stage_summaries(s_.reports);
  if (uniformity_) sum.uniformity = uniformity_summary(*uniformity_);
  sum.warnings = static_cast<std::int64_t>(s_.warnings.size());
  io::write_run_summary((dir_ / "summary.json").string(), sum);
}

void LabRun::write_warnings() {
  if (s_.warnings.empty()) return;
  std::string text;
  for (const auto& w : s_.warnings) text += w + "\n";
  write_file_atomic((dir_ / "warnings.txt").string(), text);
}

// An interrupted run's message says how to go on: from its checkpoint, else from the newest
// state it saved.
[[noreturn]] void rethrow_interrupted(const Error& e, const fs::path& dir) {
  if (has_run_checkpoint(dir.string()))
    throw Error(fmt::format("{}; to go on from its checkpoint: granlab run --resume {}", e.what(),
                            dir.string()),
                ErrorKind::interrupted);
  for (const char* state : {"isotropic.state", "prepared.state"})
    if (fs::exists(dir / state))
      throw Error(fmt::format("{}; to go on from the last saved state: granlab run CONFIG --from {}",
                              e.what(), (dir / state).string()),
                  ErrorKind::interrupted);
  throw e;
}

// --resume DIR: the run's own config (config.resolved.toml, which `cfg` was read from) must be
// the one its checkpoint was made with, and the run must not be finished.
RunCheckpoint checkpoint_to_resume(const LabConfig& cfg, const RunOptions& opt) {
  const fs::path dir(opt.out_dir);
  if (!fs::is_directory(dir)) throw Error(fmt::format("--resume {}: no such run folder", opt.out_dir));
  if (fs::exists(dir / "summary.json") && !has_run_checkpoint(opt.out_dir))
    throw Error(fmt::format("--resume {}: the run is finished (summary.json); nothing to resume",
                            opt.out_dir));
  RunCheckpoint c = read_run_checkpoint(opt.out_dir);
  for (const auto& why : c.refused)
    std::fprintf(stderr, "granlab: warning: %s; using the one before it\n", why.c_str());
  const std::string file_text =
      io::read_input_file((dir / "config.resolved.toml").string(), "config");
  if (file_text != c.record.config_toml)
    throw Error(fmt::format("--resume {}: its config.resolved.toml is not the config its "
                            "checkpoint {} was made with (was it edited?); restore it, or start "
                            "the run again with --force",
                            opt.out_dir, c.file));
  if (resolved_config_text(cfg, c.record.from_state) != c.record.config_toml)
    throw Error(fmt::format("internal: {}/config.resolved.toml does not read back to itself",
                            opt.out_dir));
  return c;
}

}  // namespace

std::optional<std::string> void_ratio_warning(double e_before_shear, double e_target) {
  if (!measurements::void_ratio_off_target(e_before_shear, e_target)) return std::nullopt;
  return fmt::format("void ratio before shearing e = {:.4f} differs from the target e_ini = {:g} "
                     "by {:+.4f} (more than {:g}): the sample is sheared from its measured state "
                     "(e = {:.4f}), not from the target",
                     e_before_shear, e_target, e_before_shear - e_target,
                     measurements::kVoidRatioTolerance, e_before_shear);
}

void run_lab(const LabConfig& cfg, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.resume) {
    RunCheckpoint from = checkpoint_to_resume(cfg, opt);
    try {
      LabRun(cfg, opt, t0, std::move(from)).resume();
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::interrupted) throw;
      rethrow_interrupted(e, opt.out_dir);
    }
    return;
  }
  const StartPoint start = start_of(opt, cfg);
  prepare_folder(opt);
  write_file_atomic((fs::path(opt.out_dir) / "config.resolved.toml").string(),
                    resolved_config_text(cfg, opt.from_state));
  try {
    LabRun(cfg, opt, t0).run(start);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::interrupted) throw;
    rethrow_interrupted(e, opt.out_dir);
  }
}

}  // namespace granlab::runs
