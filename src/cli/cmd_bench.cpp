// `granlab bench --packing FILE --steps N --threads T` — the shared static-packing benchmark
// of shared/bench/README.md, run with our own JSW law (parameter mapping: docs/benchmark.md).

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/core_latency.hpp"
#include "cli/omp_wait.hpp"
#include "core/box.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/packing.hpp"
#include "runs/lab_bench.hpp"
#include "lab/lab_config.hpp"

namespace granlab::cli {

namespace {

struct BenchOptions {
  std::string packing;
  std::string lab_state, lab_config;
  std::int64_t steps = 2000;
  int threads = 1;
  int compare_steps = 0;  // --compare-threads
};

// The JSW parameters closest to the benchmark's springs (docs/benchmark.md):
//  K_n = 2 r̄ E = kn = 2e4 N/m for the mean pair (r̄ = 2R* = 0.115 mm): E = 2e4 / 2.3e-4 Pa;
//  K_s = K_n/ξ = kn/1.5; μ = 0.5;
//  K_r = ¼ K_n R², R = β r̄ = 2βR*: K_r = β² K_n R*² = kt R*² ⇔ β² = K_s/K_n = 2/3;
//  rolling cap ζ_c F_n R/4 = ζ_c β R* F_n / 2 = 0.1 R* F_n ⇔ ζ_c = 0.2/β;
//  twisting: the Fig. 19 variant K_t = K_r = kt R*² (exact); its cap 0.65 μ F_n R = 0.53 R* F_n
//  cannot be brought to the spec's 0.1 R* F_n without changing μ (documented difference).
contact::ModelParams bench_model() {
  contact::ModelParams m;
  m.E = 2.0e4 / (2.0 * 1.15e-4);
  m.xi = 1.5;
  m.mu = 0.5;
  m.beta = std::sqrt(2.0 / 3.0);
  m.zeta_c = 0.2 / m.beta;
  m.equal_stiffness = true;
  m.rolling = true;
  m.twisting = true;
  return m;
}

// With two or more threads: the host's cross-core transfer time, measured just before the
// steps (core_latency.hpp), on stderr — what a two-thread time depends on besides the code.
void report_core_latency(int threads) {
  if (threads < 2) return;
  const std::optional<double> ns = cross_thread_transfer_ns();
  if (ns)
    std::fprintf(stderr, "granlab bench: cross-core line transfer %.0f ns (one way, two threads)\n",
                 *ns);
  else
    std::fprintf(stderr, "granlab bench: cross-core line transfer not measured (no second "
                         "thread answered)\n");
}

// The COMPARE line of `bench --compare-threads` (static or --lab): the one-thread and
// all-thread step times and the gain, and on stderr the gain of each tenth of the run (how it
// changes along a shear).
void print_thread_comparison(const runs::ThreadComparison& c, const BenchOptions& o) {
  std::printf("COMPARE stretch_steps=%d threads=%d pairs=%d one_us_per_step=%.1f "
              "all_us_per_step=%.1f gain_of_means=%.3f gain_median=%.3f gain_min=%.3f "
              "gain_max=%.3f\n",
              o.compare_steps, c.threads, c.pairs, c.one_s_per_step * 1e6, c.all_s_per_step * 1e6,
              c.all_s_per_step > 0.0 ? c.one_s_per_step / c.all_s_per_step : 0.0, c.gain_median,
              c.gain_min, c.gain_max);
  std::fflush(stdout);
  if (c.tenth_medians.empty()) return;
  std::fprintf(stderr, "granlab bench: the gain of each tenth of the run (its one-thread "
                       "stretches' median):");
  for (const double g : c.tenth_medians) std::fprintf(stderr, " %.3f", g);
  std::fprintf(stderr, "\n");
}

// The lab benchmark: the shear stage from a saved isotropic state; one BENCH line.
void run_lab_bench(const BenchOptions& o) {
  lab::LabConfig cfg = o.lab_config.empty()
                                  ? lab::default_lab_config()
                                  : lab::read_lab_config_file(o.lab_config);
  if (o.lab_config.empty()) cfg.shear.strain_rate = 1.667e-4;  // the examples' 10x rate
  prefer_short_spin(o.threads);
  omp_set_num_threads(o.threads);
  report_core_latency(o.threads);
  const runs::LabBenchResult r = runs::lab_benchmark(cfg, o.lab_state, o.steps, o.compare_steps);
  const engine::PhaseTimes& t = r.phases;
  const double rows = std::max(0.0, r.loop_s - t.total());
  auto share = [&](double x) { return 100.0 * x / r.loop_s; };
  std::printf(
      "BENCH code=granlab-lab N=%zu steps=%lld loop_s=%.3f contacts=%.0f candidates=%.0f "
      "ns_per_contact_step=%.1f "
      "ns_per_particle_step=%.1f neigh_builds=%lld threads=%d phases_pct: integrate=%.1f "
      "walls=%.1f neighbours=%.1f contacts=%.1f forces=%.1f book_keeping=%.1f rows=%.1f\n",
      r.particles, static_cast<long long>(r.steps), r.loop_s, r.mean_contacts, r.candidate_pairs,
      r.loop_s / static_cast<double>(r.steps) / std::max(1.0, r.mean_contacts) * 1e9,
      r.loop_s / static_cast<double>(r.steps) / static_cast<double>(r.particles) * 1e9,
      static_cast<long long>(r.neighbour_builds), r.threads, share(t.integrate), share(t.walls),
      share(t.neighbours), share(t.contacts), share(t.forces), share(t.book_keeping), share(rows));
  std::fflush(stdout);
  if (o.compare_steps > 0) return print_thread_comparison(runs::compare_threads(r.stretches), o);
  std::fprintf(stderr, "granlab bench --lab: %lld of the %lld steps with %d thread(s), %lld with 1 "
               "(the thread governor, docs/lab.md \"Threads\")\n",
               static_cast<long long>(r.steps - r.steps_with_one), static_cast<long long>(r.steps),
               r.threads, static_cast<long long>(r.steps_with_one));
}

void run_bench(const BenchOptions& o) {
  if (o.compare_steps > 0 && o.threads < 2)  // before any work
    throw Error("bench: --compare-threads needs --threads of 2 or more");
  if (!o.lab_state.empty()) return run_lab_bench(o);
  prefer_short_spin(o.threads);
  omp_set_num_threads(o.threads);
  const io::Packing pk = io::read_packing(o.packing);
  constexpr double rho = 2.655e13;  // kg/m³ (2650 scaled by 1e10)
  engine::ParticleSet ps;
  for (std::size_t i = 0; i < pk.centre.size(); ++i) ps.add_particle(pk.centre[i], pk.radius[i], rho);
  const Box box{{0, 0, 0}, pk.box, {true, true, true}};
  engine::SimulationConfig cfg;
  cfg.dt = 1.0e-2;
  cfg.model = bench_model();
  cfg.local_damping = 0.0;  // no background or numerical damping
  cfg.skin = 2.3e-5;        // 0.1 mean diameter
  cfg.ledger = false;
  cfg.sort_every = 20;      // sorts once, in the setup build

  // Setup (untimed): neighbour build, initial force evaluation.
  engine::Simulation sim(std::move(ps), box, cfg);
  const std::size_t contacts_start = sim.contact_count();
  const std::int64_t builds_start = sim.neighbour_builds();

  // As in a run: each stretch with one thread or all, whichever is faster now (the same bits);
  // or, with --compare-threads, stretches alternately with all threads and with one.
  engine::ThreadGovernor::Settings governor;
  governor.compare_steps = o.compare_steps;
  sim.set_thread_governor(o.threads, governor);
  report_core_latency(o.threads);
  const auto t0 = std::chrono::steady_clock::now();
  sim.step(o.steps);
  const auto t1 = std::chrono::steady_clock::now();
  const double loop_s = std::chrono::duration<double>(t1 - t0).count();

  const engine::ParticleSet& p = sim.particles();
  double vmax2 = 0.0, ke = 0.0, kerot = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    vmax2 = std::max(vmax2, norm2(p.v[i]));
    ke += 0.5 * p.mass[i] * norm2(p.v[i]);
    kerot += 0.5 * p.inertia[i] * norm2(p.w[i]);
  }
  std::printf(
      "BENCH code=granlab N=%zu steps=%lld loop_s=%.3f contacts_start=%zu contacts_end=%zu "
      "vmax_end=%.2e ke_end=%.2e kerot_end=%.2e neigh_builds=%lld\n",
      p.size(), static_cast<long long>(o.steps), loop_s, contacts_start, sim.contact_count(),
      std::sqrt(vmax2), ke, kerot, static_cast<long long>(sim.neighbour_builds() - builds_start));
  std::fflush(stdout);
  const double per_contact = loop_s / static_cast<double>(o.steps) /
                             static_cast<double>(std::max<std::size_t>(1, contacts_start)) * 1e9;
  const engine::ThreadGovernor* g = sim.thread_governor();
  const long long with_one = g ? g->steps_with_one() : o.steps;
  std::fprintf(stderr,
               "granlab bench: %.3g particle-steps/s, %.1f ns per contact per step, %d thread(s) "
               "(%lld of the steps with 1)\n",
               static_cast<double>(p.size()) * static_cast<double>(o.steps) / loop_s, per_contact,
               o.threads, with_one);
  if (o.compare_steps > 0 && g != nullptr)
    print_thread_comparison(runs::compare_threads(g->stretches()), o);
}

}  // namespace

void add_bench_command(CLI::App& app, int& status) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Run the shared static-packing DEM benchmark "
                                              "(shared/bench/README.md) and print its BENCH line");
  auto* packing = cmd->add_option("--packing", opts->packing,
                                  "packing file (Lx Ly Lz, then x y z R per line)");
  auto* lab = cmd->add_option("--lab", opts->lab_state,
                              "instead: the lab benchmark, shearing this isotropic.state "
                              "(docs/benchmark.md)");
  cmd->add_option("--config", opts->lab_config,
                  "with --lab: the test config whose shear settings to use (default: the "
                  "default test at 10x the paper's rate)")
      ->needs(lab);
  packing->excludes(lab);
  cmd->add_option("--steps", opts->steps, "number of timed steps")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000}));
  cmd->add_option("--threads", opts->threads, "OpenMP threads")->check(CLI::PositiveNumber);
  cmd->add_option("--compare-threads", opts->compare_steps,
                  "with --threads 2 or more: stretches of this many steps alternately at all "
                  "threads and at one, and a COMPARE line of what the threads gave")
      ->check(CLI::Range(1, 100000000));
  cmd->callback([opts, &status] {
    if (opts->packing.empty() && opts->lab_state.empty())
      throw Error("bench: give --packing FILE (the static-packing benchmark) or --lab "
                  "STATE (the lab benchmark)");
    run_bench(*opts);
    status = 0;
  });
}

}  // namespace granlab::cli
