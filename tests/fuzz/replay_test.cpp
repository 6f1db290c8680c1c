// The fuzz inputs in the regular suite: every seed of tests/fuzz/corpus/<target>/ and every
// input the fuzzer found, kept in tests/fuzz/regressions/<target>/, goes through the target's
// entry function (targets.hpp), which must neither crash nor throw anything but granlab::Error
// (which it catches). Built like the other tests (g++, no libFuzzer); under
// scripts/test-sanitizers.sh with ASan and UBSan. See docs/hardening.md.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "targets.hpp"

namespace granlab::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(GRANLAB_SOURCE_DIR) / "tests" / "fuzz";

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The files of one target's folder under corpus/ or regressions/, in name order.
std::vector<fs::path> inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = kFuzzDir / kind / target;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

int run(const Target& t, const std::string& bytes) {
  return t.entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

const Target& target(const std::string& name) {
  for (const auto& t : targets())
    if (t.name == name) return t;
  throw std::logic_error("no fuzz target " + name);
}

class Replay : public ::testing::TestWithParam<std::string> {};

TEST_P(Replay, SeedsAndRegressionsAreReadOrRefusedWithAnError) {
  const Target& t = target(GetParam());
  const auto seeds = inputs("corpus", t.name);
  for (const auto& kind : {"corpus", "regressions"})
    for (const auto& file : inputs(kind, t.name)) {
      SCOPED_TRACE(file.string());
      EXPECT_NO_THROW(EXPECT_EQ(run(t, read_bytes(file)), 0));
    }
  // The checkpoint targets' seeds are made at run time (a checkpoint of this build).
  if (t.name == std::string("checkpoint")) EXPECT_NO_THROW(run(t, seed_checkpoint()));
  else if (t.name == std::string("checkpoint_payload")) EXPECT_NO_THROW(run(t, seed_checkpoint_payload()));
  else EXPECT_FALSE(seeds.empty()) << "no seed in tests/fuzz/corpus/" << t.name;
}

INSTANTIATE_TEST_SUITE_P(Fuzz, Replay,
                         ::testing::Values("config", "campaign", "packing", "probe_path",
                                           "checkpoint", "checkpoint_payload"),
                         [](const auto& p) { return p.param; });

TEST(Fuzz, EveryTargetIsReplayed) {
  EXPECT_EQ(targets().size(), 6u);
  for (const auto& kind : {"corpus", "regressions"}) {
    if (!fs::is_directory(kFuzzDir / kind)) continue;
    for (const auto& e : fs::directory_iterator(kFuzzDir / kind)) {
      if (!e.is_directory()) continue;
      const std::string name = e.path().filename().string();
      EXPECT_NO_THROW(target(name)) << kind << "/" << name << " is no fuzz target";
    }
  }
}

// The payload target's header is the one Simulation::save writes: put around the seed's
// payload it gives back the seed file byte for byte.
TEST(Fuzz, PayloadHeaderIsTheCheckpointHeader) {
  const std::string file = seed_checkpoint();
  ASSERT_GT(file.size(), 28u);
  EXPECT_EQ(checkpoint_with_header(seed_checkpoint_payload()), file);
}

// A small deterministic sweep over the checkpoint seed, for the suite without libFuzzer: the
// file cut at every 64th length, and each byte of the payload's first 2 KiB (the label, the
// config, the box, the walls and the ledger: their flags, modes and numbers) set to 0xff — no
// value of a bool or an enum — behind a valid checksum. Each is read or refused with a
// granlab::Error.
TEST(Fuzz, CheckpointSeedCutAndChangedByteByByte) {
  const std::string file = seed_checkpoint();
  for (std::size_t n = 0; n < file.size(); n += 64) {
    SCOPED_TRACE(n);
    EXPECT_NO_THROW(run(target("checkpoint"), file.substr(0, n)));
  }
  const std::string payload = seed_checkpoint_payload();
  for (std::size_t k = 0; k < std::min<std::size_t>(payload.size(), 2048); ++k) {
    std::string changed = payload;
    changed[k] = '\xff';
    SCOPED_TRACE(k);
    EXPECT_NO_THROW(run(target("checkpoint_payload"), changed));
  }
}

}  // namespace
}  // namespace granlab::fuzz
