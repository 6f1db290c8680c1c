// The bad-input table: every kind of input a user gives — config, campaign, saved state,
// packing, probe path, CLI flags, output folder — wrong in the ways a careful or a hostile user
// would try, each with the exit status it must give (docs/cli.md, "Exit status") and a fragment
// of the one-line message. None may crash, hang, run the defaults instead, or write a run.

#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "support/run_granlab.hpp"
#include "support/tiny_lab.hpp"

namespace fs = std::filesystem;
using granlab::testing::read_file;
using granlab::testing::run_granlab;
using granlab::testing::write_file;

namespace {

constexpr int kInput = 2, kIo = 5;

std::string tiny() {
  return granlab::testing::tiny_lab_config("ctc", "0.004",
                                           "snapshot_strains = []\nfigures = false\n");
}
// The tiny config with the first `from` replaced by `to`.
std::string tiny_with(const std::string& from, const std::string& to) {
  std::string t = tiny();
  t.replace(t.find(from), from.size(), to);
  return t;
}
// The tiny config with `lines` added at the top of table `table` ("" = the root).
std::string tiny_plus(const std::string& table, const std::string& lines) {
  if (table.empty()) return lines + tiny();
  const std::string head = "[" + table + "]\n";
  std::string t = tiny();
  const auto at = t.find(head);
  if (at == std::string::npos) return t + head + lines;
  t.insert(at + head.size(), lines);
  return t;
}

const std::string kPacking = "1e-3 1e-3 1e-3\n5e-4 5e-4 5e-4 1e-4\n2e-4 2e-4 2e-4 1e-4\n";
const std::string kCampaign = "base = \"base.toml\"\n[campaign]\nname = \"t\"\n";

struct Case {
  std::string name;
  std::function<void(const fs::path&)> setup;  // writes the inputs into the case's folder
  std::string args;                            // {d} = the case's folder
  int status;
  std::string fragment;
};

std::string expand(std::string s, const fs::path& d) {
  for (std::size_t at; (at = s.find("{d}")) != std::string::npos;) s.replace(at, 3, d.string());
  return s;
}

auto file(const std::string& name, const std::string& text) {
  return [=](const fs::path& d) { write_file(d / name, text); };
}
auto config(const std::string& text) { return file("c.toml", text); }
auto both(std::function<void(const fs::path&)> a, std::function<void(const fs::path&)> b) {
  return [=](const fs::path& d) {
    a(d);
    b(d);
  };
}
void nothing(const fs::path&) {}

// A saved state of the tiny lab (made once per test process), copied into a case's folder.
const fs::path& tiny_states() {
  static const fs::path dir = [] {
    const fs::path d = granlab::testing::scratch_dir("bad_input_states");
    write_file(d / "c.toml", tiny());
    const auto r = run_granlab("run " + (d / "c.toml").string() + " --out " + (d / "run").string() +
                                   " --quiet --no-figures --stop-after isotropic",
                               d);
    EXPECT_EQ(r.status, 0) << r.err;
    return d / "run";
  }();
  return dir;
}
auto state(const std::string& as, std::function<void(std::string&)> damage = {}) {
  return [=](const fs::path& d) {
    std::string bytes = read_file(tiny_states() / "isotropic.state");
    if (damage) damage(bytes);
    std::ofstream(d / as, std::ios::binary) << bytes;
  };
}

std::vector<Case> cases() {
  const std::string run = "run {d}/c.toml --out {d}/out --quiet --no-figures";
  std::vector<Case> c = {
      // --- config files ---
      {"config missing", nothing, run, kInput, "no such TOML config file"},
      {"config is a folder", [](const fs::path& d) { fs::create_directory(d / "c.toml"); }, run,
       kInput, "is a folder"},
      {"config is /dev/zero", nothing, "run /dev/zero --out {d}/out --quiet", kInput,
       "not a regular file"},
      {"config is a FIFO", [](const fs::path& d) { ::mkfifo((d / "c.toml").c_str(), 0644); }, run,
       kInput, "not a regular file"},
      {"config check of a folder", [](const fs::path& d) { fs::create_directory(d / "c.toml"); },
       "config --check {d}/c.toml", kInput, "is a folder"},
      {"TOML syntax error", config("[assembly\nn_particles = 3\n"), run, kInput, "TOML syntax error"},
      {"unknown root key", config(tiny_plus("", "colour = 3\n")), run, kInput, "unknown key 'colour'"},
      {"unknown table key", config(tiny_plus("shear", "rate = 1\n")), run, kInput, "unknown key 'shear.rate'"},
      {"final strain above 1", config(tiny_with("final_strain = 0.004", "final_strain = 2.0")), run,
       kInput, "shear.final_strain = 2"},
      {"too few spheres", config(tiny_with("n_particles = 300", "n_particles = 1")), run, kInput,
       "assembly.n_particles"},
      {"spheres as text", config(tiny_with("n_particles = 300", "n_particles = \"many\"")), run, kInput,
       "assembly.n_particles"},
      {"negative beta", config(tiny_plus("model", "beta = -0.1\n")), run, kInput, "model.beta"},
      {"friction as text", config(tiny_plus("model", "mu = \"high\"\n")), run, kInput, "model.mu"},
      {"unknown test", config(tiny_with("test = \"ctc\"", "test = \"tx\"")), run, kInput, "must be one of"},
      {"zero time step", config(tiny_plus("engine", "dt = 0.0\n")), run, kInput, "engine.dt"},
      {"NaN time step", config(tiny_plus("engine", "dt = nan\n")), run, kInput, "engine.dt"},
      {"infinite strain rate", config(tiny_with("strain_rate = 5e-4", "strain_rate = inf")), run, kInput,
       "shear.strain_rate"},
      {"negative seed", config(tiny_with("seed = 3", "seed = -1")), run, kInput, "seed"},
      {"fewer spheres than layers", config(tiny_with("n_particles = 300", "n_particles = 2")), run,
       kInput, "fewer than the 3 layers"},
      {"snapshot beyond the shear", config(tiny_with("snapshot_strains = []", "snapshot_strains = [0.5]")),
       run, kInput, "beyond shear.final_strain"},
      {"shear of zero steps", config(tiny_with("strain_rate = 5e-4", "strain_rate = 1e6")), run, kInput,
       "at least 100 are needed"},
      {"a time step of 1e-300", config(tiny_plus("engine", "dt = 1e-300\n")), run, kInput,
       "would never end"},
      {"a compaction that never ends", config(tiny_with("compaction_strain_rate = 1e-2", "compaction_strain_rate = 1e-300")),
       run, kInput, "preparation would never end"},
      {"5e7 spheres in a 1 mm box", config(tiny_with("n_particles = 300", "n_particles = 50000000")), run,
       kInput, "more than 50 box widths"},
      {"box narrower than a sphere", config(tiny_with("box_x = 1.0e-3", "box_x = 1.0e-4")), run, kInput,
       "narrower than two of the largest"},
      {"d_max below d_min", config(tiny_plus("assembly.psd", "d_min = 3e-4\nd_max = 2e-4\n")), run,
       kInput, "assembly.psd.d_max"},
      {"unknown preparation sample", config(tiny_with("sample = \"custom\"", "sample = \"wet\"")), run,
       kInput, "must be one of"},
      {"void ratio list of text", config(tiny_with("void_ratios = [1.0, 0.95, 0.9]", "void_ratios = [\"a\"]")),
       run, kInput, "preparation.void_ratios"},
      {"negative sigma3", config(tiny_plus("isotropic", "sigma3 = -1e5\n")), run, kInput, "isotropic.sigma3"},
      {"oversized config",
       config(std::string(17u << 20, '#')), run, kInput, "more than the"},
      // --- CLI flags ---
      {"unknown subcommand", nothing, "frobnicate", kInput, "subcommand"},
      {"unknown flag", config(tiny()), run + " --colour", kInput, "--colour"},
      {"threads not a number", config(tiny()), run + " --threads many", kInput, "--threads"},
      {"threads out of range", config(tiny()), run + " --threads 99999", kInput, "--threads"},
      {"threads huge", config(tiny()), run + " --threads 1e300", kInput, "--threads"},
      {"stop-after an unknown stage", config(tiny()), run + " --stop-after shear", kInput, "--stop-after"},
      {"jobs zero", file("camp.toml", kCampaign), "campaign {d}/camp.toml --jobs 0", kInput, "--jobs"},
      {"bench without a packing or state", nothing, "bench --steps 10", kInput, "bench"},
      {"bench with zero steps", file("p.txt", kPacking), "bench --packing {d}/p.txt --steps 0", kInput,
       "--steps"},
      {"bench with 1e26 steps", file("p.txt", kPacking),
       "bench --packing {d}/p.txt --steps 99999999999999999999999999", kInput, "--steps"},
      {"figure of no such number", nothing, "figure 99 --runs {d} --out {d}/fig", kInput, "99"},
      // --- output folder ---
      {"output folder is a file", both(config(tiny()), file("out", "x")), run, kInput, "is not a folder"},
      {"output folder holds a run",
       both(config(tiny()),
            [](const fs::path& d) {
              fs::create_directories(d / "out");
              write_file(d / "out" / "history.csv", "x");
            }),
       run, kInput, "already holds a run"},
      {"output folder cannot be made", config(tiny()), "run {d}/c.toml --out /proc/granlab/out --quiet",
       kIo, "/proc/granlab"},
      // --- saved states (--from) ---
      {"state missing", config(tiny()), run + " --from {d}/none.state", kInput, "no such file"},
      {"state is text", both(config(tiny()), file("s.state", "hello")), run + " --from {d}/s.state",
       kInput, "not a granlab checkpoint"},
      {"state is a folder", both(config(tiny()), [](const fs::path& d) { fs::create_directory(d / "s.state"); }),
       run + " --from {d}/s.state", kInput, "not a regular file"},
      {"state truncated", both(config(tiny()), state("s.state", [](std::string& b) { b.resize(b.size() / 2); })),
       run + " --from {d}/s.state", kInput, "truncated"},
      {"state with a flipped bit", both(config(tiny()), state("s.state", [](std::string& b) { b[b.size() / 2] ^= 4; })),
       run + " --from {d}/s.state", kInput, "checksum"},
      {"state of another version", both(config(tiny()), state("s.state", [](std::string& b) { b[8] = 2; })),
       run + " --from {d}/s.state", kInput, "version 2"},
      {"state with other N", both(config(tiny_with("n_particles = 300", "n_particles = 200")), state("s.state")),
       run + " --from {d}/s.state", kInput, "assembly.n_particles = 300"},
      {"state with other sigma3", both(config(tiny_plus("isotropic", "sigma3 = 2e5\n")), state("s.state")),
       run + " --from {d}/s.state", kInput, "isotropic.sigma3 = 1e+05"},
      {"state with other seed", both(config(tiny_with("seed = 3", "seed = 9")), state("s.state")),
       run + " --from {d}/s.state", kInput, "seed = 3"},
      {"bench --lab with a prepared state",
       [](const fs::path& d) {
         fs::copy_file(tiny_states() / "prepared.state", d / "p.state");
         write_file(d / "c.toml", tiny());
       },
       "bench --lab {d}/p.state --config {d}/c.toml --steps 10", kInput, "not an isotropic.state"},
      {"bench --compare-threads on one thread", file("p.txt", kPacking),
       "bench --packing {d}/p.txt --steps 10 --threads 1 --compare-threads 5", kInput,
       "--compare-threads needs --threads of 2 or more"},
      {"bench --lab --compare-threads on one thread",
       both(file("c.toml", tiny()), state("i.state")),
       "bench --lab {d}/i.state --config {d}/c.toml --steps 10 --threads 1 --compare-threads 5",
       kInput, "--compare-threads needs --threads of 2 or more"},
      {"bench --lab --compare-threads of zero steps", both(file("c.toml", tiny()), state("i.state")),
       "bench --lab {d}/i.state --config {d}/c.toml --steps 10 --threads 2 --compare-threads 0",
       kInput, "--compare-threads"},
      // --- packings (bench --packing) ---
      {"packing missing", nothing, "bench --packing {d}/p.txt --steps 10", kInput, "no such packing file"},
      {"packing empty", file("p.txt", ""), "bench --packing {d}/p.txt --steps 10", kInput, "empty packing"},
      {"packing with a box only", file("p.txt", "1e-3 1e-3 1e-3\n"), "bench --packing {d}/p.txt --steps 10",
       kInput, "holds no spheres"},
      {"packing with a fifth column", file("p.txt", "1e-3 1e-3 1e-3\n5e-4 5e-4 5e-4 1e-4 7\n"),
       "bench --packing {d}/p.txt --steps 10", kInput, "four numbers"},
      {"packing with a bad box", file("p.txt", "1e-3 -1 1e-3\n5e-4 5e-4 5e-4 1e-4\n"),
       "bench --packing {d}/p.txt --steps 10", kInput, "box lengths"},
      {"packing with a zero radius", file("p.txt", "1e-3 1e-3 1e-3\n5e-4 5e-4 5e-4 0\n"),
       "bench --packing {d}/p.txt --steps 10", kInput, "radius"},
      {"packing centre outside", file("p.txt", "1e-3 1e-3 1e-3\n5e-3 5e-4 5e-4 1e-4\n"),
       "bench --packing {d}/p.txt --steps 10", kInput, "outside"},
      {"packing is a folder", [](const fs::path& d) { fs::create_directory(d / "p.txt"); },
       "bench --packing {d}/p.txt --steps 10", kInput, "is a folder"},
      // --- campaigns ---
      {"campaign missing", nothing, "campaign {d}/camp.toml --dry-run", kInput, "no such campaign file"},
      {"campaign is a folder", [](const fs::path& d) { fs::create_directory(d / "camp.toml"); },
       "campaign {d}/camp.toml --dry-run", kInput, "is a folder"},
      {"campaign syntax error", file("camp.toml", "[campaign\n"), "campaign {d}/camp.toml --dry-run", kInput,
       "TOML syntax error"},
      {"campaign unknown key", both(file("base.toml", tiny()), file("camp.toml", kCampaign + "colour = 1\n")),
       "campaign {d}/camp.toml --dry-run", kInput, "colour"},
      {"campaign base missing", file("camp.toml", kCampaign), "campaign {d}/camp.toml --dry-run", kInput,
       "base.toml"},
      {"campaign from_state missing",
       both(file("base.toml", tiny()),
            file("camp.toml", kCampaign + "[[variant]]\nname = \"v\"\nfrom_state = \"none.state\"\n")),
       "campaign {d}/camp.toml --dry-run", kInput, "no such file"},
      {"campaign --only of no run", both(file("base.toml", tiny()), file("camp.toml", kCampaign)),
       "campaign {d}/camp.toml --dry-run --only nobody", kInput, "no such run"},
      {"campaign folder in use",
       [](const fs::path& d) {
         write_file(d / "base.toml", tiny());
         write_file(d / "camp.toml", kCampaign);
         fs::create_directories(d / "out");
         // held by this test process while the command runs (released at exit)
         const int fd = ::open((d / "out" / "campaign.lock").c_str(), O_RDWR | O_CREAT, 0644);
         ::flock(fd, LOCK_EX | LOCK_NB);
       },
       "campaign {d}/camp.toml --out {d}/out --quiet --no-figures", kInput, "in use by another"},
      // --- probe cases and paths ---
      {"probe case missing", nothing, "contact {d}/case.toml", kInput, "no such TOML config file"},
      {"probe path missing", file("case.toml", "mode = \"frame\"\ndt = 1e-2\npath = \"path.csv\"\n"),
       "contact {d}/case.toml", kInput, "no such CSV table file"},
      {"probe path is a folder",
       both(file("case.toml", "mode = \"frame\"\ndt = 1e-2\npath = \"path.csv\"\n"),
            [](const fs::path& d) { fs::create_directory(d / "path.csv"); }),
       "contact {d}/case.toml", kInput, "is a folder"},
      {"probe path with a short row",
       both(file("case.toml", "mode = \"frame\"\ndt = 1e-2\npath = \"path.csv\"\n"),
            file("path.csv", "du_n,du_sx,du_sy,dtheta_rx,dtheta_ry,dtheta_t\n1e-7,0,0\n")),
       "contact {d}/case.toml", kInput, "path.csv"},
      {"probe overlap of 1 m",
       both(file("case.toml", "mode = \"frame\"\ndt = 1e-2\npath = \"path.csv\"\n"),
            file("path.csv", "du_n,du_sx,du_sy,dtheta_rx,dtheta_ry,dtheta_t\n1.0,0,0,0,0,0\n")),
       "contact {d}/case.toml", kInput, "small overlaps"},
      {"probe coincident centres",
       both(file("case.toml", "mode = \"kinematic\"\ndt = 1e-2\npath = \"path.csv\"\n"),
            file("path.csv",
                 "x_i,y_i,z_i,vx_i,vy_i,vz_i,wx_i,wy_i,wz_i,x_j,y_j,z_j,vx_j,vy_j,vz_j,wx_j,wy_j,wz_j\n"
                 "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n")),
       "contact {d}/case.toml", kInput, "small overlaps"},
      {"probe unknown key", file("case.toml", "mode = \"frame\"\ndt = 1e-2\npath = \"p.csv\"\nspeed = 1\n"),
       "contact {d}/case.toml", kInput, "speed"},
  };
  return c;
}

TEST(BadInput, EachIsRefusedWithItsStatusAndMessage) {
  const auto all = cases();
  EXPECT_GE(all.size(), 60u);
  int k = 0;
  for (const Case& c : all) {
    SCOPED_TRACE(c.name);
    const fs::path d = granlab::testing::scratch_dir("bad_input_" + std::to_string(k++));
    c.setup(d);
    const auto r = run_granlab(expand(c.args, d), d);
    EXPECT_EQ(r.status, c.status) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n') <= 2, true) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / "out" / "history.csv") && c.name != "output folder holds a run")
        << c.name << ": a run was written";
  }
}

TEST(BadInput, ATitleWithNewlinesAndQuotesReadsBack) {
  // The resolved config of a hostile title is TOML that reads back as the same config.
  const fs::path d = granlab::testing::scratch_dir("bad_input_title");
  write_file(d / "c.toml", "title = \"line one\\nline \\\"two\\\" \\\\ \\t end\"\n" + tiny());
  const auto first = run_granlab("config --check " + (d / "c.toml").string(), d);
  ASSERT_EQ(first.status, 0) << first.err;
  write_file(d / "again.toml", first.out);
  const auto second = run_granlab("config --check " + (d / "again.toml").string(), d);
  ASSERT_EQ(second.status, 0) << second.err;
  auto body = [](const std::string& s) { return s.substr(s.find('\n') + 1); };  // less the heading
  EXPECT_EQ(body(first.out), body(second.out));
  EXPECT_NE(first.out.find("title = \"line one\\nline \\\"two\\\" \\\\ \\t end\""), std::string::npos)
      << first.out;
}

}  // namespace
