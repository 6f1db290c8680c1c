// Kill tests (docs/outputs.md, "Checkpoints"): a small run killed by SIGKILL at random points
// in each of its stages, then continued with `granlab run --resume DIR`, gives every output file
// byte for byte as a run that never stopped (summary.json less its wall clock) — history.csv,
// fabric.csv, psd.csv, warnings.txt, the snapshots and the saved states. The kill points are
// drawn, per seed, inside each stage: once the run's newest checkpoint is that of the stage's
// start, after a random fraction of the stage's length in the uninterrupted run.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/run_summary.hpp"
#include "support/run_granlab.hpp"
#include "support/run_outputs.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;
using namespace granlab::testing;

namespace {

// The tiny lab test with a checkpoint every 2000 steps, snapshots at 0 and 5 %.
void write_config(const fs::path& file) {
  write_file(file, tiny_lab_config("ctc", "0.05",
                                   "snapshot_strains = [0.0, 0.05]\nfigures = false\n"
                                   "checkpoint_steps = 2000\n"));
}

std::vector<std::string> run_args(const fs::path& d, const std::string& out) {
  return {"run", (d / "c.toml").string(), "--out", (d / out).string(), "--quiet", "--threads", "1"};
}

// The stages of the uninterrupted run with their length in wall clock [s] (those that ran
// steps).
struct Window {
  std::string stage;
  double length;
};
std::vector<Window> stage_windows(const fs::path& run) {
  const auto sum = granlab::io::read_run_summary((run / "summary.json").string());
  std::vector<Window> out;
  for (const auto& s : sum.stages)
    if (s.steps > 0) out.push_back({s.name, s.wall_clock_s});
  return out;
}

// Wait until the newest checkpoint of `run` is one of `stage` (the one of its start, at
// least), or the process has ended; false then.
bool wait_for_stage(pid_t pid, const fs::path& run, const std::string& stage) {
  const std::string tag = "run_stage = \"" + stage + "\"";
  for (;;) {
    if (::waitpid(pid, nullptr, WNOHANG) != 0) return false;
    try {
      if (granlab::engine::read_checkpoint_label((run / "checkpoint.state").string()).find(tag) !=
          std::string::npos)
        return true;
    } catch (const granlab::Error&) {  // not written yet, or being replaced
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void kill_and_resume_in_every_stage(unsigned seed) {
  const fs::path d = scratch_dir("resume_kill_" + std::to_string(seed));
  write_config(d / "c.toml");
  ASSERT_EQ(run_granlab("run " + (d / "c.toml").string() + " --out " + (d / "ref").string() +
                            " --quiet --threads 1",
                        d)
                .status,
            0);
  const auto windows = stage_windows(d / "ref");
  ASSERT_GE(windows.size(), 5u);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  int resumed = 0, finished = 0;
  for (const Window& w : windows) {
    const double at = u(rng) * w.length;  // into the stage [s]
    const std::string name = "k_" + w.stage;
    const fs::path out = d / name;
    const pid_t pid = start_granlab(run_args(d, name), d);
    if (wait_for_stage(pid, out, w.stage))
      std::this_thread::sleep_for(std::chrono::duration<double>(at));
    const int killed = signal_and_wait(pid, SIGKILL);
    if (killed == 0) {  // it ended before the kill came
      ++finished;
    } else {
      ASSERT_EQ(killed, 128 + SIGKILL);
      const auto r = run_granlab("run --resume " + out.string() + " --quiet --threads 2", d);
      ASSERT_EQ(r.status, 0) << r.err;
      ++resumed;
      const auto from = r.err.find("resuming");
      std::fprintf(stderr, "seed %u: killed %.3f s into %s; %s", seed, at, w.stage.c_str(),
                   from == std::string::npos ? "\n" : r.err.substr(from).c_str());
    }
    EXPECT_EQ(differing_outputs(d / "ref", out), std::vector<std::string>{})
        << "killed " << at << " s into " << w.stage;
    EXPECT_FALSE(fs::exists(out / "checkpoint.state")) << "a finished run keeps no checkpoint";
  }
  std::fprintf(stderr, "seed %u: %d kills resumed, %d too late (the run had ended)\n", seed,
               resumed, finished);
  EXPECT_GE(resumed + 1, static_cast<int>(windows.size())) << "the kills land inside the run";
}

TEST(ResumeKill, Seed1EveryStageResumesToTheSameBytes) { kill_and_resume_in_every_stage(1); }
TEST(ResumeKill, Seed2EveryStageResumesToTheSameBytes) { kill_and_resume_in_every_stage(2); }

}  // namespace
