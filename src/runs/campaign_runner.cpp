#include "runs/campaign_runner.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "io/run_summary.hpp"
#include "io/stage_names.hpp"
#include "core/atomic_file.hpp"
#include "runs/run_record.hpp"
#include "runs/saved_state.hpp"
#include "runs/worker_pool.hpp"

namespace granlab::runs {

using namespace granlab::lab;  // the lab's configs, sessions and stages

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string last_line(const fs::path& log) {
  std::istringstream in(read_text(log));
  std::string line, last;
  while (std::getline(in, line)) {
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last.empty() ? "(no output in " + log.string() + ")" : last;
}

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

std::string csv_field(std::string v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

// The resolved value of a dotted key in a run's config ("" if not read).
std::string resolved_value(const LabConfig& cfg, const std::string& dotted) {
  const auto dot = dotted.rfind('.');
  const std::string table = dot == std::string::npos ? "" : dotted.substr(0, dot);
  const std::string key = dot == std::string::npos ? dotted : dotted.substr(dot + 1);
  for (const auto& e : cfg.resolved.entries())
    if (e.table == table && e.key == key) return e.value;
  return "";
}

// The columns of campaign.csv after the varied keys: values of each run's summary.json.
const std::pair<const char*, double io::RunSummary::*> kCsvNumbers[] = {
    {"peak_phi_deg", &io::RunSummary::peak_phi_deg},
    {"residual_phi_deg", &io::RunSummary::residual_phi_deg},
    {"q_cs", &io::RunSummary::q_cs},
    {"p_cs", &io::RunSummary::p_cs},
    {"e_cs", &io::RunSummary::e_cs},
    {"CN_cs", &io::RunSummary::CN_cs},
    {"wall_clock_s", &io::RunSummary::wall_clock_s},
};

// One worker process: a preparation or a run.
struct Task {
  bool is_prep = false;
  std::string label;                 // run name or preparation key
  fs::path dir;
  std::vector<std::string> args;     // after the binary
  std::string config_text;           // written to dir/config.toml at launch
  std::string prep_text;             // preparation tasks: written to dir/preparation.txt
  int prep = -1;                     // runs: index of the preparation task (-1 = ready)
  std::size_t run = 0;               // runs: index in spec.runs
  enum State { waiting, running, ok, failed } state = waiting;
  pid_t pid = -1;
  Clock::time_point started;
  double seconds = 0.0;
  std::string message;
};

// A preparation is ready when its state is a complete, valid prepared state of this build.
bool prepared_ready(const fs::path& dir, const std::string& prep_text) {
  if (!fs::exists(dir / "summary.json") || read_text(dir / "preparation.txt") != prep_text) return false;
  try {
    return saved_state_stage((dir / "prepared.state").string()) == io::stage_names::prepared;
  } catch (const Error&) {
    return false;  // made again
  }
}

// One campaign in this session: the plan (which runs and preparations are to be made), then
// the workers, up to `jobs` at once, with campaign.log, campaign.csv and progress lines.
class Campaign {
 public:
  Campaign(const CampaignSpec& spec, const CampaignOptions& opt)
      : spec_(spec),
        opt_(opt),
        t0_(Clock::now()),
        out_(opt.out_dir),
        jobs_(opt.jobs > 0 ? opt.jobs : spec.jobs),
        threads_(std::to_string(spec.threads_per_job)),
        status_(spec.runs.size(), "pending") {
    res_.total = static_cast<long>(spec.runs.size());
  }

  CampaignResult run();

 private:
  std::vector<bool> selected_runs() const;
  void plan(const std::vector<bool>& selected);
  void plan_run(std::size_t k, std::map<std::string, int>& prep_task);
  void print_plan(const std::vector<bool>& selected) const;
  void open_output();
  [[noreturn]] void stop_workers();
  void run_workers();
  void start_ready_tasks();
  bool reap_finished_tasks();
  void finished(Task& t, const WorkerExit& exit);
  void launch(Task& t);
  void fail_run(Task& t, const std::string& why);
  void draw_figures();
  void write_csv() const;
  void progress();
  void note(const std::string& m);
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

  const CampaignSpec& spec_;
  const CampaignOptions& opt_;
  const Clock::time_point t0_;
  const fs::path out_;
  const long jobs_;
  const std::string threads_;  // --threads of every worker
  CampaignResult res_;
  std::vector<Task> tasks_;
  std::vector<std::string> status_;             // per run: "pending", "done" or "failed"
  std::map<std::string, std::string> messages_;  // run name -> failure message
  long n_runs_ = 0, n_preps_ = 0;                // tasks of this session
  long running_ = 0, runs_done_ = 0, runs_failed_ = 0, preps_done_ = 0;
  double run_seconds_ = 0.0, prep_seconds_ = 0.0;
  std::ofstream log_;
  FolderLock lock_;
};

CampaignResult Campaign::run() {
  const std::vector<bool> selected = selected_runs();
  plan(selected);
  if (opt_.dry_run) {
    print_plan(selected);
    return res_;
  }
  open_output();
  run_workers();
  res_.done = runs_done_;
  res_.failed = runs_failed_;
  draw_figures();
  res_.wall_clock_s = elapsed();
  note(fmt::format("campaign {} ended: {} runs done now, {} finished earlier, {} failed, {} pending; {}",
                   spec_.name, res_.done, res_.skipped, res_.failed,
                   res_.total - res_.done - res_.skipped - res_.failed, duration_text(res_.wall_clock_s)));
  return res_;
}

// Which runs: all, or the --only names (which must exist).
std::vector<bool> Campaign::selected_runs() const {
  std::vector<bool> selected(spec_.runs.size(), opt_.only.empty());
  for (const auto& n : opt_.only) {
    bool found = false;
    for (std::size_t k = 0; k < spec_.runs.size(); ++k)
      if (spec_.runs[k].name == n) selected[k] = found = true;
    if (!found)
      throw Error(fmt::format("campaign {}: --only {}: no such run (the runs are listed by "
                              "--dry-run and in campaign.resolved.toml)", spec_.file, n));
  }
  return selected;
}

// The plan: skip finished runs, refuse a changed finished config, share preparations.
void Campaign::plan(const std::vector<bool>& selected) {
  std::map<std::string, int> prep_task;  // key -> task index (-1: ready from earlier)
  for (std::size_t k = 0; k < spec_.runs.size(); ++k) {
    const CampaignRun& r = spec_.runs[k];
    const fs::path dir = out_ / "runs" / r.name;
    if (!fs::exists(dir / "summary.json") && has_run_checkpoint(dir.string()) && selected[k] &&
        !opt_.force && read_text(dir / "config.toml") != r.config_text)
      throw Error(fmt::format("campaign {}: run {} stopped with a checkpoint of a different config "
                              "({}); pass --force to start it again with the new one, or remove "
                              "that folder",
                              spec_.file, r.name, (dir / "config.toml").string()));
    if (fs::exists(dir / "summary.json")) {  // finished
      if (read_text(dir / "config.toml") == r.config_text) {
        status_[k] = "done";
        if (selected[k]) ++res_.skipped;
        continue;
      }
      if (selected[k] && !opt_.force)
        throw Error(fmt::format("campaign {}: run {} finished with a different config ({}); pass "
                                "--force to re-run it, or remove that folder",
                                spec_.file, r.name, (dir / "config.toml").string()));
    }
    if (selected[k]) plan_run(k, prep_task);
  }
  for (const auto& t : tasks_) (t.is_prep ? n_preps_ : n_runs_)++;
}

// The task of run k, after the task of its preparation when that is still to be made.
void Campaign::plan_run(std::size_t k, std::map<std::string, int>& prep_task) {
  const CampaignRun& r = spec_.runs[k];
  const fs::path dir = out_ / "runs" / r.name;
  Task t;
  t.label = r.name;
  t.dir = dir;
  t.run = k;
  t.config_text = r.config_text;
  t.args = {"run", (dir / "config.toml").string(), "--out", dir.string(), "--quiet",
            "--no-figures", "--threads", threads_};
  std::string from = r.from_state;
  if (r.from_state.empty()) {
    const fs::path pdir = out_ / "prepared" / r.prep_key;
    from = (pdir / "prepared.state").string();
    if (!prepared_ready(pdir, r.prep_text)) {
      auto it = prep_task.find(r.prep_key);
      if (it == prep_task.end()) {
        Task p;
        p.is_prep = true;
        p.label = r.prep_key;
        p.dir = pdir;
        p.config_text = r.config_text;
        p.prep_text = r.prep_text;
        p.args = {"run", (pdir / "config.toml").string(), "--out", pdir.string(), "--stop-after",
                  io::stage_names::prepared, "--quiet", "--no-figures", "--threads", threads_};
        it = prep_task.emplace(r.prep_key, static_cast<int>(tasks_.size())).first;
        tasks_.push_back(std::move(p));
      }
      t.prep = it->second;
    } else if (prep_task.count(r.prep_key) == 0) {
      prep_task.emplace(r.prep_key, -1);
      ++res_.preparations_reused;
    }
  }
  t.args.insert(t.args.end(), {"--from", from});
  tasks_.push_back(std::move(t));
}

void Campaign::print_plan(const std::vector<bool>& selected) const {
  std::printf("campaign %s: %ld runs (%ld finished, %ld to run), %ld preparations to make, %ld reused; "
              "jobs = %ld, threads_per_job = %ld; output %s\n",
              spec_.name.c_str(), res_.total, res_.skipped, n_runs_, n_preps_, res_.preparations_reused,
              jobs_, spec_.threads_per_job, out_.string().c_str());
  for (std::size_t k = 0; k < spec_.runs.size(); ++k) {
    const auto& r = spec_.runs[k];
    std::string vals;
    for (const auto& [key, v] : r.varied) vals += fmt::format(" {}={}", key, v);
    std::printf("  %-34s %-8s prep %s%s\n", r.name.c_str(),
                !selected[k] ? "-" : status_[k] == "done" ? "done" : "to-run",
                r.prep_key.empty() ? ("from " + r.from_state).c_str() : r.prep_key.c_str(), vals.c_str());
  }
}

void Campaign::open_output() {
  fs::create_directories(out_);
  lock_ = lock_campaign_folder(out_);  // before anything in it is cleared or written
  fs::create_directories(out_ / "runs");
  fs::create_directories(out_ / "prepared");
  write_file_atomic((out_ / "campaign.resolved.toml").string(), campaign_resolved_toml(spec_));
  log_.open(out_ / "campaign.log", std::ios::app);
  note(fmt::format("campaign {} ({}): {} runs, {} finished earlier, {} to run, {} preparations to make; "
                   "jobs = {}, threads_per_job = {}",
                   spec_.name, spec_.file, res_.total, res_.skipped, n_runs_, n_preps_, jobs_,
                   spec_.threads_per_job));
  write_csv();
}

// Until no worker runs: start what can start, wait, collect the ended workers.
void Campaign::run_workers() {
  progress();
  auto last_progress = Clock::now();
  for (;;) {
    if (interrupt_signal() != 0) stop_workers();  // and throws
    start_ready_tasks();
    if (running_ == 0) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(opt_.poll_seconds));
    const bool changed = reap_finished_tasks();
    if (changed) write_csv();
    if (changed || Clock::now() - last_progress > std::chrono::duration<double>(opt_.progress_seconds)) {
      progress();
      last_progress = Clock::now();
    }
  }
  write_csv();
}

// Preparations first, then runs whose preparation is ready; a run whose preparation failed
// fails with it.
void Campaign::start_ready_tasks() {
  for (int pass = 0; pass < 2; ++pass)
    for (auto& t : tasks_) {
      if (running_ >= jobs_) break;
      if (t.state != Task::waiting || t.is_prep != (pass == 0)) continue;
      if (!t.is_prep && t.prep >= 0) {
        const Task& p = tasks_[static_cast<std::size_t>(t.prep)];
        if (p.state == Task::failed) {
          fail_run(t, fmt::format("preparation {} failed: {}", p.label, p.message));
          continue;
        }
        if (p.state != Task::ok) continue;
      }
      launch(t);
    }
}

// Whether any running worker ended (each one that did is booked).
bool Campaign::reap_finished_tasks() {
  bool changed = false;
  for (auto& t : tasks_) {
    if (t.state != Task::running) continue;
    const std::optional<WorkerExit> exit = poll_worker(t.pid);
    if (!exit) continue;
    --running_;
    changed = true;
    finished(t, *exit);
  }
  return changed;
}

void Campaign::finished(Task& t, const WorkerExit& exit) {
  t.seconds = std::chrono::duration<double>(Clock::now() - t.started).count();
  const std::string why =
      exit.lost       ? "lost the worker process"
      : exit.signaled ? fmt::format("killed by signal {}; {}", exit.signal, last_line(t.dir / "run.log"))
                      : fmt::format("exit status {}: {}", exit.status, last_line(t.dir / "run.log"));
  if (t.is_prep) {
    const bool ok = exit.ok() && fs::exists(t.dir / "prepared.state");
    t.state = ok ? Task::ok : Task::failed;
    t.message = ok ? "" : why;
    ++preps_done_;
    if (ok) {
      ++res_.preparations_run;
      prep_seconds_ += t.seconds;
    }
    note(fmt::format("{} preparation {} in {}{}", ok ? "finished" : "FAILED", t.label,
                     duration_text(t.seconds), ok ? "" : ": " + why));
  } else if (exit.ok() && fs::exists(t.dir / "summary.json")) {
    t.state = Task::ok;
    status_[t.run] = "done";
    ++runs_done_;
    run_seconds_ += t.seconds;
    note(fmt::format("finished run {} in {}", t.label, duration_text(t.seconds)));
  } else {
    fail_run(t, why);
  }
}

// SIGINT or SIGTERM: every running worker is sent SIGTERM and waited for (each stops at its
// next chunk of steps, its files complete), the interrupted runs stay pending, and the campaign
// stops with the interruption. Running the command again resumes it.
void Campaign::stop_workers() {
  std::vector<std::string> stopped;
  for (auto& t : tasks_)
    if (t.state == Task::running) {
      signal_worker(t.pid);
      stopped.push_back(t.label);
    }
  for (auto& t : tasks_)
    if (t.state == Task::running) {
      wait_worker(t.pid);
      t.state = Task::waiting;
      --running_;
    }
  write_csv();
  note(fmt::format("campaign {} interrupted; stopped {}; run the same command again to resume",
                   spec_.name, stopped.empty() ? std::string("no worker") : fmt::format("{}", fmt::join(stopped, ", "))));
  throw interrupted_error(fmt::format("(campaign {}: {} worker(s) stopped, their runs left pending)",
                                      spec_.name, stopped.size()));
}

// A task whose folder holds a checkpoint of the same config (a worker stopped or killed
// mid-run) continues from it (run --resume; a damaged one fails the run with the reason, the
// folder kept); any other unfinished folder is cleared and the task starts afresh (plan()
// refuses a checkpoint of another config unless --force).
void Campaign::launch(Task& t) {
  const bool resume = has_run_checkpoint(t.dir.string()) &&
                      fs::exists(t.dir / "config.resolved.toml") &&
                      read_text(t.dir / "config.toml") == t.config_text &&
                      (!t.is_prep || read_text(t.dir / "preparation.txt") == t.prep_text);
  std::vector<std::string> args = t.args;
  if (resume) {
    args = {"run", "--resume", t.dir.string(), "--quiet", "--no-figures", "--threads", threads_};
  } else {
    fs::remove_all(t.dir);  // a half-finished folder is cleared
    fs::create_directories(t.dir);
    write_file_atomic((t.dir / "config.toml").string(), t.config_text);
    if (t.is_prep) write_file_atomic((t.dir / "preparation.txt").string(), t.prep_text);
  }
  t.pid = spawn_worker(opt_.binary, args, (t.dir / "run.log").string(), resume);
  t.started = Clock::now();
  t.state = Task::running;
  ++running_;
  std::string command;
  for (const auto& a : args) command += a + " ";
  note(fmt::format("{} {} {}: {} {}", resume ? "resume" : "start",
                   t.is_prep ? "preparation" : "run", t.label, opt_.binary, command));
}

void Campaign::fail_run(Task& t, const std::string& why) {
  t.state = Task::failed;
  t.message = why;
  status_[t.run] = "failed";
  messages_[t.label] = why;
  ++runs_failed_;
  note(fmt::format("FAILED run {}: {}", t.label, why));
  if (opt_.progress != nullptr)
    std::fprintf(opt_.progress, "campaign %s: run %s failed: %s\n", spec_.name.c_str(),
                 t.label.c_str(), why.c_str());
}

// The plots of the runs finished in this session (a failure is a warning: the run is done).
void Campaign::draw_figures() {
  if (!opt_.figures) return;
  for (const auto& t : tasks_) {
    if (t.is_prep || t.state != Task::ok || !spec_.runs[t.run].lab.output.figures) continue;
    try {
      opt_.figures(t.dir.string());
    } catch (const Error& e) {
      note(fmt::format("warning: run {} is complete but its plots are not: {}", t.label, e.what()));
      if (opt_.progress != nullptr)
        std::fprintf(opt_.progress, "granlab: warning: run %s is complete but its plots are not: %s\n",
                     t.label.c_str(), e.what());
    }
  }
}

// campaign.csv: a row per run with its status, varied values and summary numbers.
void Campaign::write_csv() const {
  std::string csv = "name,status";
  for (const auto& k : spec_.varied_keys) csv.append(",").append(csv_field(k));
  for (const auto& [name, member] : kCsvNumbers) csv.append(",").append(name);
  csv += ",message\n";
  for (std::size_t k = 0; k < spec_.runs.size(); ++k) {
    const auto& r = spec_.runs[k];
    csv.append(csv_field(r.name)).append(",").append(status_[k]);
    for (const auto& key : spec_.varied_keys) csv.append(",").append(csv_field(resolved_value(r.lab, key)));
    io::RunSummary sum;  // all NaN: blank cells, also when summary.json cannot be read
    if (status_[k] == "done") {
      try {
        sum = io::read_run_summary((out_ / "runs" / r.name / "summary.json").string());
      } catch (const Error&) {
      }
    }
    for (const auto& [name, member] : kCsvNumbers) {
      const double v = sum.*member;
      csv.append(",").append((std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string()));
    }
    const auto m = messages_.find(r.name);
    csv.append(",").append(m == messages_.end() ? std::string() : csv_field(m->second)).append("\n");
  }
  write_file_atomic((out_ / "campaign.csv").string(), csv);
}

void Campaign::progress() {
  const double avg_run = runs_done_ > 0 ? run_seconds_ / static_cast<double>(runs_done_) : NAN;
  const double avg_prep = preps_done_ > 0 ? prep_seconds_ / static_cast<double>(preps_done_) : avg_run;
  const double left = (static_cast<double>(n_runs_ - runs_done_ - runs_failed_) * avg_run +
                       static_cast<double>(n_preps_ - preps_done_) * avg_prep) /
                      static_cast<double>(std::min<long>(jobs_, std::max<long>(1, n_runs_)));
  const std::string line =
      fmt::format("campaign {}: {}/{} runs done, {} running, {} failed, preparations {}/{}, "
                  "elapsed {}, about {} left",
                  spec_.name, runs_done_ + res_.skipped, n_runs_ + res_.skipped, running_,
                  runs_failed_, preps_done_, n_preps_, duration_text(elapsed()), duration_text(left));
  note(line);
  if (opt_.progress != nullptr) std::fprintf(opt_.progress, "%s\n", line.c_str());
}

void Campaign::note(const std::string& m) {
  log_ << fmt::format("[{:>8}] {}\n", duration_text(elapsed()), m) << std::flush;
}

}  // namespace

CampaignResult run_campaign(const CampaignSpec& spec, const CampaignOptions& opt) {
  return Campaign(spec, opt).run();
}

}  // namespace granlab::runs
