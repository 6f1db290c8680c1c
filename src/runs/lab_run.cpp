#include "runs/lab_run.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>
#include <map>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/history_csv.hpp"
#include "io/input_file.hpp"
#include "io/run_summary.hpp"
#include "io/stage_names.hpp"
#include "io/vtu_writer.hpp"
#include "lab/preparation.hpp"
#include "lab/stages.hpp"
#include "measurements/measurement_sphere.hpp"
#include "measurements/void_ratio.hpp"
#include "runs/history_columns.hpp"
#include "runs/lab_summary.hpp"
#include "runs/progress.hpp"
#include "runs/run_outputs.hpp"
#include "runs/run_record.hpp"
#include "runs/saved_state.hpp"

namespace granlab::runs {

using namespace granlab::lab;  // the lab's configs, sessions and stages

namespace fs = std::filesystem;
namespace stage_names = io::stage_names;

namespace {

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
