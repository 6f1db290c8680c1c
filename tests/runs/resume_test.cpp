// `granlab run --resume DIR` (docs/outputs.md, "Checkpoints"; docs/cli.md): SIGTERM writes a
// checkpoint and says how to go on; a damaged newest checkpoint (bit flip in its data or its
// header, truncation, another version, a state that is no run's checkpoint) is refused by name
// and the one before it is used, to the same bytes as a run that never stopped; with no valid
// checkpoint, a finished run or an edited config the resume is refused with its reason.

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "support/run_granlab.hpp"
#include "support/run_outputs.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;
using namespace granlab::testing;

namespace {

void overwrite(const fs::path& file, std::size_t offset, const std::string& bytes) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(offset));
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void flip_byte(const fs::path& file, std::size_t offset) {
  std::string b = file_bytes(file).substr(offset, 1);
  b[0] = static_cast<char>(b[0] ^ 0x10);
  overwrite(file, offset, b);
}

// Whether the newest checkpoint of run folder `run` is one of `stage` (false while none is
// written or one is being replaced).
bool newest_checkpoint_is(const fs::path& run, const std::string& stage) {
  try {
    return granlab::engine::read_checkpoint_label((run / "checkpoint.state").string())
               .find("run_stage = \"" + stage + "\"") != std::string::npos;
  } catch (const granlab::Error&) {
    return false;
  }
}

class Resume : public ::testing::Test {
 protected:
  // The uninterrupted run, and one stopped by SIGTERM once it has two checkpoints (in a folder
  // of the test's own: ctest runs each test in a process of its own, two at a time).
  void SetUp() override {
    d_ = scratch_dir(std::string("resume_") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_file(d_ / "c.toml", tiny_lab_config("ctc", "0.05",
                                              "snapshot_strains = [0.0, 0.05]\nfigures = false\n"
                                              "checkpoint_steps = 500\n"));
    ASSERT_EQ(run_granlab("run " + (d_ / "c.toml").string() + " --out " + (d_ / "ref").string() +
                              " --quiet --threads 1",
                          d_)
                  .status,
              0);
    const pid_t pid = start_granlab({"run", (d_ / "c.toml").string(), "--out",
                                     (d_ / "stopped").string(), "--quiet", "--threads", "1"},
                                    d_);
    // Signalled once it has two checkpoints and has reached isotropic compression: no sphere
    // is placed after that, so the signal is caught within a step ("at step N"), never during
    // a layer's placement (which says "while placing sphere ...").
    const auto t0 = std::chrono::steady_clock::now();
    while (!(fs::exists(d_ / "stopped" / "checkpoint.prev.state") &&
             newest_checkpoint_is(d_ / "stopped", "isotropic")) &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    status_ = signal_and_wait(pid, SIGTERM);
    message_ = read_file(d_ / "bg_stderr.txt");
  }

  // A copy of the stopped run to damage and resume.
  static fs::path copy_of_stopped(const std::string& name) {
    const fs::path to = d_ / name;
    fs::remove_all(to);
    fs::copy(d_ / "stopped", to, fs::copy_options::recursive);
    return to;
  }

  static CommandResult resume(const fs::path& run) {
    return run_granlab("run --resume " + run.string() + " --quiet --threads 2", d_);
  }

  // The newest checkpoint damaged by `damage`: refused with `why`, the previous one used.
  static void expect_fallback(const std::string& name, void (*damage)(const fs::path&),
                              const std::string& why) {
    const fs::path run = copy_of_stopped(name);
    damage(run / "checkpoint.state");
    const auto r = resume(run);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("checkpoint '" + (run / "checkpoint.state").string() + "' " + why),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("using the one before it"), std::string::npos) << r.err;
    EXPECT_EQ(differing_outputs(d_ / "ref", run), std::vector<std::string>{});
  }

  static inline fs::path d_;
  static inline int status_ = -1;
  static inline std::string message_;
};

TEST_F(Resume, SigtermWritesACheckpointAndSaysHowToGoOn) {
  EXPECT_EQ(status_, 143) << message_;
  EXPECT_NE(message_.find("interrupted by SIGTERM at step"), std::string::npos) << message_;
  EXPECT_NE(message_.find("granlab run --resume " + (d_ / "stopped").string()), std::string::npos)
      << message_;
  EXPECT_TRUE(fs::exists(d_ / "stopped" / "checkpoint.state"));
  EXPECT_FALSE(fs::exists(d_ / "stopped" / "summary.json"));
}

TEST_F(Resume, AnUndamagedCheckpointGivesTheSameBytes) {
  const fs::path run = copy_of_stopped("intact");
  const auto r = resume(run);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("resuming " + run.string() + " at step"), std::string::npos) << r.err;
  EXPECT_EQ(differing_outputs(d_ / "ref", run), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(run / "checkpoint.state"));
  EXPECT_FALSE(fs::exists(run / "checkpoint.prev.state"));
}

// Each damage of the newest checkpoint, with the reason it is refused for.
TEST_F(Resume, EachDamagedNewestCheckpointFallsBackToThePreviousOne) {
  struct Case {
    const char* name;
    void (*damage)(const fs::path&);
    const char* why;
  };
  const Case cases[] = {
      {"flip_data", [](const fs::path& f) { flip_byte(f, fs::file_size(f) / 2); },
       "is corrupt (its checksum does not match its contents)"},
      {"flip_magic", [](const fs::path& f) { flip_byte(f, 2); }, "is not a granlab checkpoint"},
      {"truncated", [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) / 3); },
       "is truncated or padded"},
      {"version", [](const fs::path& f) { overwrite(f, 8, std::string("\x04\0\0\0", 4)); },
       "has version 4, this build reads version 5"},
      {"foreign",
       [](const fs::path& f) {
         fs::copy_file(d_ / "ref" / "isotropic.state", f, fs::copy_options::overwrite_existing);
       },
       "holds no run record"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    expect_fallback(c.name, c.damage, c.why);
  }
}

TEST_F(Resume, NoValidCheckpointIsRefusedNamingEach) {
  const fs::path run = copy_of_stopped("both_bad");
  fs::resize_file(run / "checkpoint.state", 10);
  flip_byte(run / "checkpoint.prev.state", fs::file_size(run / "checkpoint.prev.state") - 1);
  const auto r = resume(run);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no valid checkpoint"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((run / "checkpoint.state").string() + "' is truncated"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find((run / "checkpoint.prev.state").string() + "' is corrupt"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(run / "checkpoint.prev.state")) << "a refused checkpoint is kept";
}

TEST_F(Resume, AnEditedConfigIsRefused) {
  const fs::path run = copy_of_stopped("edited");
  std::ofstream(run / "config.resolved.toml", std::ios::app) << "# edited\n";
  const auto r = resume(run);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("is not the config its checkpoint"), std::string::npos) << r.err;
}

TEST_F(Resume, AFinishedRunOrAFolderThatIsNoRunIsRefused) {
  auto r = resume(d_ / "ref");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("the run is finished"), std::string::npos) << r.err;
  r = resume(d_ / "nowhere");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("not a run folder"), std::string::npos) << r.err;
  r = run_granlab("run " + (d_ / "c.toml").string() + " --resume " + (d_ / "ref").string(), d_);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("excludes"), std::string::npos) << r.err;
}

}  // namespace
