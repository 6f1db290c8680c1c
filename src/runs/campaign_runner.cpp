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
#include "io/run_summary.hpp"
#include "io/stage_names.hpp"
#include "io/text_file.hpp"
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

bool prepared_ready(const fs::path& dir, const std::string& prep_text) {
  return fs::exists(dir / "prepared.state") && fs::exists(dir / "prepared.state.stage") &&
         fs::exists(dir / "summary.json") && read_text(dir / "preparation.txt") == prep_text;
}

}  // namespace

CampaignResult run_campaign(const CampaignSpec& spec, const CampaignOptions& opt) {
  const auto t0 = Clock::now();
  const fs::path out(opt.out_dir);
  const long jobs = opt.jobs > 0 ? opt.jobs : spec.jobs;
  const std::string threads = std::to_string(spec.threads_per_job);
  CampaignResult res;
  res.total = static_cast<long>(spec.runs.size());

  // Which runs: --only names must exist.
  std::vector<bool> selected(spec.runs.size(), opt.only.empty());
  for (const auto& n : opt.only) {
    bool found = false;
    for (std::size_t k = 0; k < spec.runs.size(); ++k)
      if (spec.runs[k].name == n) selected[k] = found = true;
    if (!found)
      throw Error(fmt::format("campaign {}: --only {}: no such run (the runs are listed by "
                              "--dry-run and in campaign.resolved.toml)", spec.file, n));
  }

  // Plan: skip finished runs, refuse a changed finished config, share preparations.
  std::vector<Task> tasks;
  std::map<std::string, int> prep_task;  // key -> task index
  std::vector<std::string> status(spec.runs.size(), "pending");
  for (std::size_t k = 0; k < spec.runs.size(); ++k) {
    const CampaignRun& r = spec.runs[k];
    const fs::path dir = out / "runs" / r.name;
    const bool finished = fs::exists(dir / "summary.json");
    if (finished) {
      if (read_text(dir / "config.toml") == r.config_text) {
        status[k] = "done";
        if (selected[k]) ++res.skipped;
        continue;
      }
      if (selected[k] && !opt.force)
        throw Error(fmt::format("campaign {}: run {} finished with a different config ({}); pass "
                                "--force to re-run it, or remove that folder",
                                spec.file, r.name, (dir / "config.toml").string()));
    }
    if (!selected[k]) continue;
    Task t;
    t.label = r.name;
    t.dir = dir;
    t.run = k;
    t.config_text = r.config_text;
    t.args = {"run", (dir / "config.toml").string(), "--out", dir.string(), "--quiet",
              "--no-figures", "--threads", threads};
    std::string from = r.from_state;
    if (r.from_state.empty()) {
      const fs::path pdir = out / "prepared" / r.prep_key;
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
          p.args = {"run", (pdir / "config.toml").string(), "--out", pdir.string(),
                    "--stop-after", io::stage_names::prepared, "--quiet", "--no-figures", "--threads", threads};
          it = prep_task.emplace(r.prep_key, static_cast<int>(tasks.size())).first;
          tasks.push_back(std::move(p));
        }
        t.prep = it->second;
      } else if (prep_task.count(r.prep_key) == 0) {
        prep_task.emplace(r.prep_key, -1);
        ++res.preparations_reused;
      }
    }
    t.args.insert(t.args.end(), {"--from", from});
    tasks.push_back(std::move(t));
  }
  long n_runs = 0, n_preps = 0;
  for (const auto& t : tasks) (t.is_prep ? n_preps : n_runs)++;

  if (opt.dry_run) {
    std::printf("campaign %s: %ld runs (%ld finished, %ld to run), %ld preparations to make, %ld reused; "
                "jobs = %ld, threads_per_job = %ld; output %s\n",
                spec.name.c_str(), res.total, res.skipped, n_runs, n_preps, res.preparations_reused,
                jobs, spec.threads_per_job, out.string().c_str());
    for (std::size_t k = 0; k < spec.runs.size(); ++k) {
      const auto& r = spec.runs[k];
      std::string vals;
      for (const auto& [key, v] : r.varied) vals += fmt::format(" {}={}", key, v);
      std::printf("  %-34s %-8s prep %s%s\n", r.name.c_str(),
                  !selected[k] ? "-" : status[k] == "done" ? "done" : "to-run",
                  r.prep_key.empty() ? ("from " + r.from_state).c_str() : r.prep_key.c_str(), vals.c_str());
    }
    return res;
  }

  fs::create_directories(out / "runs");
  fs::create_directories(out / "prepared");
  io::write_text_file_atomic((out / "campaign.resolved.toml").string(), campaign_resolved_toml(spec));
  std::ofstream log(out / "campaign.log", std::ios::app);
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto note = [&](const std::string& m) {
    log << fmt::format("[{:>8}] {}\n", duration_text(elapsed()), m) << std::flush;
  };
  note(fmt::format("campaign {} ({}): {} runs, {} finished earlier, {} to run, {} preparations to make; "
                   "jobs = {}, threads_per_job = {}",
                   spec.name, spec.file, res.total, res.skipped, n_runs, n_preps, jobs, spec.threads_per_job));

  std::map<std::string, std::string> messages;  // run name -> failure message
  auto write_csv = [&] {
    std::string csv = "name,status";
    for (const auto& k : spec.varied_keys) csv.append(",").append(csv_field(k));
    for (const auto& [name, member] : kCsvNumbers) csv.append(",").append(name);
    csv += ",message\n";
    for (std::size_t k = 0; k < spec.runs.size(); ++k) {
      const auto& r = spec.runs[k];
      csv.append(csv_field(r.name)).append(",").append(status[k]);
      for (const auto& key : spec.varied_keys) csv.append(",").append(csv_field(resolved_value(r.lab, key)));
      io::RunSummary sum;  // all NaN: blank cells, also when summary.json cannot be read
      if (status[k] == "done") {
        try {
          sum = io::read_run_summary((out / "runs" / r.name / "summary.json").string());
        } catch (const Error&) {
        }
      }
      for (const auto& [name, member] : kCsvNumbers) {
        const double v = sum.*member;
        csv.append(",").append((std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string()));
      }
      const auto m = messages.find(r.name);
      csv.append(",").append(m == messages.end() ? std::string() : csv_field(m->second)).append("\n");
    }
    io::write_text_file_atomic((out / "campaign.csv").string(), csv);
  };
  write_csv();

  long running = 0, runs_done = 0, runs_failed = 0, preps_done = 0;
  double run_seconds = 0.0, prep_seconds = 0.0;
  auto progress = [&] {
    const double avg_run = runs_done > 0 ? run_seconds / static_cast<double>(runs_done) : NAN;
    const double avg_prep = preps_done > 0 ? prep_seconds / static_cast<double>(preps_done) : avg_run;
    const double left = (static_cast<double>(n_runs - runs_done - runs_failed) * avg_run +
                         static_cast<double>(n_preps - preps_done) * avg_prep) /
                        static_cast<double>(std::min<long>(jobs, std::max<long>(1, n_runs)));
    const std::string line =
        fmt::format("campaign {}: {}/{} runs done, {} running, {} failed, preparations {}/{}, "
                    "elapsed {}, about {} left",
                    spec.name, runs_done + res.skipped, n_runs + res.skipped, running, runs_failed,
                    preps_done, n_preps, duration_text(elapsed()),
                    duration_text(left));
    note(line);
    if (opt.progress != nullptr) std::fprintf(opt.progress, "%s\n", line.c_str());
  };

  auto launch = [&](Task& t) {
    fs::remove_all(t.dir);  // a half-finished folder is cleared
    fs::create_directories(t.dir);
    io::write_text_file_atomic((t.dir / "config.toml").string(), t.config_text);
    if (t.is_prep) io::write_text_file_atomic((t.dir / "preparation.txt").string(), t.prep_text);
    t.pid = spawn_worker(opt.binary, t.args, (t.dir / "run.log").string());
    t.started = Clock::now();
    t.state = Task::running;
    ++running;
    note(fmt::format("start {} {}: {} {}", t.is_prep ? "preparation" : "run", t.label, opt.binary,
                     [&] { std::string s; for (const auto& a : t.args) s += a + " "; return s; }()));
  };
  auto fail_run = [&](Task& t, const std::string& why) {
    t.state = Task::failed;
    t.message = why;
    status[t.run] = "failed";
    messages[t.label] = why;
    ++runs_failed;
    note(fmt::format("FAILED run {}: {}", t.label, why));
    if (opt.progress != nullptr) std::fprintf(opt.progress, "campaign %s: run %s failed: %s\n",
                                              spec.name.c_str(), t.label.c_str(), why.c_str());
  };

  progress();
  auto last_progress = Clock::now();
  for (;;) {
    // Start what can start: preparations first, then runs whose preparation is ready.
    for (int pass = 0; pass < 2; ++pass)
      for (auto& t : tasks) {
        if (running >= jobs) break;
        if (t.state != Task::waiting || t.is_prep != (pass == 0)) continue;
        if (!t.is_prep && t.prep >= 0) {
          const Task& p = tasks[static_cast<std::size_t>(t.prep)];
          if (p.state == Task::failed) {
            fail_run(t, fmt::format("preparation {} failed: {}", p.label, p.message));
            continue;
          }
          if (p.state != Task::ok) continue;
        }
        launch(t);
      }
    if (running == 0) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(opt.poll_seconds));
    bool changed = false;
    for (auto& t : tasks) {
      if (t.state != Task::running) continue;
      const std::optional<WorkerExit> exit = poll_worker(t.pid);
      if (!exit) continue;
      --running;
      changed = true;
      t.seconds = std::chrono::duration<double>(Clock::now() - t.started).count();
      const bool exited_ok = exit->ok();
      const std::string why =
          exit->lost       ? "lost the worker process"
          : exit->signaled ? fmt::format("killed by signal {}; {}", exit->signal, last_line(t.dir / "run.log"))
                           : fmt::format("exit status {}: {}", exit->status, last_line(t.dir / "run.log"));
      if (t.is_prep) {
        const bool ok = exited_ok && fs::exists(t.dir / "prepared.state");
        t.state = ok ? Task::ok : Task::failed;
        t.message = ok ? "" : why;
        if (ok) {
          ++preps_done;
          ++res.preparations_run;
          prep_seconds += t.seconds;
        } else {
          ++preps_done;
        }
        note(fmt::format("{} preparation {} in {}{}", ok ? "finished" : "FAILED", t.label,
                         duration_text(t.seconds), ok ? "" : ": " + why));
      } else if (exited_ok && fs::exists(t.dir / "summary.json")) {
        t.state = Task::ok;
        status[t.run] = "done";
        ++runs_done;
        run_seconds += t.seconds;
        note(fmt::format("finished run {} in {}", t.label, duration_text(t.seconds)));
      } else {
        fail_run(t, why);
      }
    }
    if (changed) write_csv();
    if (changed || Clock::now() - last_progress > std::chrono::duration<double>(opt.progress_seconds)) {
      progress();
      last_progress = Clock::now();
    }
  }
  write_csv();
  res.done = runs_done;
  res.failed = runs_failed;

  if (opt.figures)
    for (const auto& t : tasks)
      if (!t.is_prep && t.state == Task::ok && spec.runs[t.run].lab.output.figures) {
        try {
          opt.figures(t.dir.string());
        } catch (const Error& e) {
          note(fmt::format("warning: run {} is complete but its plots are not: {}", t.label, e.what()));
          if (opt.progress != nullptr)
            std::fprintf(opt.progress, "granlab: warning: run %s is complete but its plots are not: %s\n",
                         t.label.c_str(), e.what());
        }
      }
  res.wall_clock_s = elapsed();
  note(fmt::format("campaign {} ended: {} runs done now, {} finished earlier, {} failed, {} pending; {}",
                   spec.name, res.done, res.skipped, res.failed,
                   res.total - res.done - res.skipped - res.failed, duration_text(res.wall_clock_s)));
  return res;
}

}  // namespace granlab::runs
