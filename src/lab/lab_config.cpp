#include "lab/lab_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "io/model_config.hpp"

namespace granlab::lab {

using io::KeyDoc;

std::vector<double> preset_void_ratios(const std::string& sample) {
  // docs/lab.md, "Under-compaction layers"
  if (sample == "dense") return {0.73, 0.71, 0.69, 0.67, 0.65};
  if (sample == "loose") return {0.88, 0.87, 0.86, 0.85, 0.84};
  return {};
}

double preset_preparation_friction(const std::string& sample) {
  return sample == "loose" ? 1.0 : 0.0;  // docs/lab.md, "Under-compaction layers"
}

namespace {

void read_assembly(io::TomlSection& t, AssemblyConfig& a) {
  a.n_particles = t.integer("n_particles", a.n_particles, 2, 50000000,
                            {"-", "number of spheres"});
  a.box_x = t.number("box_x", a.box_x, io::positive(), {"m", "box width along x (σ3 direction)"});
  a.box_y = t.number("box_y", a.box_y, io::positive(),
                     {"m", "box width along y (σ2; fixed in PSC)"});
  a.density = t.number("density", a.density, io::positive(),
                       {"kg/m^3", "particle density (2655 scaled by 1e10 for quasi-static steps)"});
  io::TomlSection p = t.table("psd");
  const std::string kind = p.string("kind", "uniform", {"uniform", "table"},
                                    {"", "diameters uniform by number, or a % finer table"});
  const double d_min = p.number("d_min", 1.6e-4, io::positive(), {"m", "smallest diameter (uniform)"});
  const double d_max = p.number("d_max", 2.6e-4, io::positive(), {"m", "largest diameter (uniform)"});
  const auto diam = p.number_list("diameters", {}, io::positive(),
                                  {"m", "sieve diameters of the table, increasing (table)"});
  const auto finer = p.number_list("percent_finer", {}, io::closed(0, 100),
                                   {"%", "% finer by weight at each diameter, 0 ... 100 (table)"});
  p.finish();
  if (kind == "uniform") {
    if (!(d_min <= d_max))
      p.fail("d_max", fmt::format("= {:g}: must be >= assembly.psd.d_min = {:g}", d_max, d_min));
    a.psd = Psd::uniform_by_number(d_min, d_max);
  } else {
    if (diam.size() != finer.size() || diam.size() < 2)
      p.fail("percent_finer", fmt::format("has {} values for {} diameters: give at least 2 "
                                          "rows, one % finer per diameter",
                                          finer.size(), diam.size()));
    std::vector<PsdRow> rows;
    for (std::size_t k = 0; k < diam.size(); ++k) rows.push_back(PsdRow{diam[k], finer[k]});
    try {
      a.psd = Psd::from_table(rows);
    } catch (const Error& e) {
      p.fail("diameters", std::string(": ") + e.what());
    }
  }
}

void read_engine(io::TomlSection& t, EngineSettings& e) {
  e.dt = t.number("dt", e.dt, io::positive(), {"s", "time step"});
  e.local_damping = t.number("local_damping", e.local_damping, io::from_up_to(0, 1, true),
                             {"-", "PFC local damping coefficient alpha"});
  e.skin = t.number("skin", e.skin, io::non_negative(),
                    {"m", "Verlet skin; 0 = 0.1 mean diameter"});
  e.threads = t.integer("threads", e.threads, 0, 1024, {"-", "OpenMP threads; 0 = all cores"});
  e.refuse_unstable_dt =
      t.boolean("refuse_unstable_dt", e.refuse_unstable_dt,
                {"", "refuse a time step above the stable limit (false: warn and go on)"});
  e.servo_relaxation = t.number("servo_relaxation", e.servo_relaxation, io::Range{0, 1, true, false},
                                {"-", "wall servo: fraction of the stress error removed per step"});
  e.servo_max_speed = t.number("servo_max_speed", e.servo_max_speed, io::non_negative(),
                               {"m/s", "wall servo speed cap; 0 = 0.01 r_min per step"});
  t.finish();
}

void read_preparation(io::TomlSection& t, PreparationConfig& p) {
  p.sample = t.string("sample", p.sample, {"dense", "loose", "custom"},
                      {"", "UCM preset: dense (e 0.73 ... 0.65, mu 0) or loose (0.88 ... 0.84, mu 1)"});
  if (p.sample == "custom" && !t.has("void_ratios"))
    t.fail("void_ratios", "is missing: sample = \"custom\" needs the layer targets");
  p.void_ratios = t.number_list("void_ratios", preset_void_ratios(p.sample), io::positive(),
                                {"-", "void ratio of the whole assembly after each layer"});
  if (p.void_ratios.empty()) t.fail("void_ratios", "is empty: give one target per layer");
  p.mu = t.number("mu", preset_preparation_friction(p.sample), io::non_negative(),
                  {"-", "friction during preparation (beta = 0 during preparation)"});
  p.generation_solid_fraction =
      t.number("generation_solid_fraction", p.generation_solid_fraction, io::Range{0, 0.45, true, false},
               {"-", "solid fraction at which each new layer is generated"});
  p.compaction_strain_rate =
      t.number("compaction_strain_rate", p.compaction_strain_rate, io::positive(),
               {"1/s", "top-wall speed over the current height while compacting a layer"});
  p.vertical_stress = t.number("vertical_stress", p.vertical_stress, io::positive(),
                               {"Pa", "vertical stress of the stage after the layers"});
  p.equilibrium_ratio = t.number("equilibrium_ratio", p.equilibrium_ratio, io::positive(),
                                 {"-", "equilibrium: mean unbalanced / mean contact force below this"});
  p.equilibrium_motion =
      t.number("equilibrium_motion", p.equilibrium_motion, io::positive(),
               {"-", "and mean particle motion per step / mean diameter below this"});
  p.equilibrium_max_steps = t.integer("equilibrium_max_steps", p.equilibrium_max_steps, 1, 1L << 40,
                                      {"-", "step limit of each equilibrium phase"});
  p.relaxation = t.string("relaxation", p.relaxation, {"fire", "damping"},
                          {"", "preparation dynamics: FIRE minimisation, or local damping"});
  t.finish();
}

void read_isotropic(io::TomlSection& t, IsotropicConfig& c) {
  c.sigma3 = t.number("sigma3", c.sigma3, io::positive(), {"Pa", "isotropic confining stress"});
  c.stress_tolerance = t.number("stress_tolerance", c.stress_tolerance, io::Range{0, 1, true, true},
                                {"-", "done when every wall stress is within this of sigma3"});
  c.equilibrium_ratio = t.number("equilibrium_ratio", c.equilibrium_ratio, io::positive(),
                                 {"-", "and the unbalanced-force ratio is below this"});
  c.equilibrium_motion = t.number("equilibrium_motion", c.equilibrium_motion, io::positive(),
                                  {"-", "and mean particle motion per step / mean diameter below this"});
  c.max_steps = t.integer("max_steps", c.max_steps, 1, 1L << 40, {"-", "step limit of the stage"});
  t.finish();
}

void read_shear(io::TomlSection& t, ShearConfig& c) {
  c.test = t.string("test", c.test, {"ctc", "psc"},
                    {"", "conventional triaxial (lateral servo) or plane strain (y walls fixed)"});
  c.strain_rate = t.number("strain_rate", c.strain_rate, io::positive(),
                           {"1/s", "axial engineering strain rate (paper: 0.1 %/min)"});
  c.final_strain = t.number("final_strain", c.final_strain, io::Range{0, 0.8, true, false},
                            {"-", "axial strain at the end of the test"});
  t.finish();
}

void read_output(io::TomlSection& t, OutputConfig& o) {
  o.history_strain_interval = t.number("history_strain_interval", o.history_strain_interval,
                                       io::positive(), {"-", "history row every this much axial strain"});
  o.history_step_interval = t.integer("history_step_interval", o.history_step_interval, 1, 1L << 40,
                                      {"-", "history row every this many steps before shearing"});
  o.snapshot_strains = t.number_list("snapshot_strains", o.snapshot_strains, io::closed(0, 0.8),
                                     {"-", "axial strains of the VTU snapshots during shearing"});
  o.snapshots = t.boolean("snapshots", o.snapshots, {"", "write ParaView snapshots (VTU + PVD)"});
  o.figures = t.boolean("figures", o.figures, {"", "draw the run's PNG plots at the end"});
  o.progress_seconds = t.number("progress_seconds", o.progress_seconds, io::positive(),
                                {"s", "progress line every this many seconds"});
  o.checkpoint_minutes =
      t.number("checkpoint_minutes", o.checkpoint_minutes, io::closed(0, 1e6),
               {"min", "a checkpoint (checkpoint.state, for run --resume) every this much wall "
                       "clock; also at every stage's start and on SIGINT/SIGTERM (0: only those)"});
  o.checkpoint_steps =
      t.integer("checkpoint_steps", o.checkpoint_steps, 0, 1L << 40,
                {"-", "a checkpoint every this many steps as well (0: none by steps)"});
  t.finish();
}

}  // namespace

namespace {
// Steps that a run would take: a shear of too few steps measures nothing, and one of too many
// (a Δt or a rate many orders of magnitude off) would never end. Layer compaction advances the
// top wall at compaction_strain_rate of the current height, so each layer takes about
// ln(solid fraction ratio) / (rate Δt) steps (the last layer's ratio is the largest).
constexpr double kMinShearSteps = 100, kMaxSteps = 1e10;
void check_run_length(const LabConfig& c, const std::string& name) {
  const double dt = c.engine.dt;
  const double shear_steps = c.shear.final_strain / (c.shear.strain_rate * dt);
  if (!(shear_steps >= kMinShearSteps))
    throw Error(fmt::format("{}: shear.strain_rate = {:g} 1/s with engine.dt = {:g} s gives {:.3g} "
                            "steps to shear.final_strain = {:g}; at least {:g} are needed: lower the "
                            "rate or the time step",
                            name, c.shear.strain_rate, dt, shear_steps, c.shear.final_strain,
                            kMinShearSteps));
  if (!(shear_steps <= kMaxSteps))
    throw Error(fmt::format("{}: shear.strain_rate = {:g} 1/s with engine.dt = {:g} s gives {:.3g} "
                            "steps to shear.final_strain = {:g}, more than {:g}: the run would "
                            "never end; raise the rate or the time step",
                            name, c.shear.strain_rate, dt, shear_steps, c.shear.final_strain, kMaxSteps));
  double e_min = 1e300;
  for (double e : c.preparation.void_ratios) e_min = std::min(e_min, e);
  const double ratio = (1.0 / (1.0 + e_min)) / c.preparation.generation_solid_fraction;
  const double compaction_steps =
      std::log(std::max(ratio, 2.0)) / (c.preparation.compaction_strain_rate * dt);
  if (!(compaction_steps <= kMaxSteps))
    throw Error(fmt::format("{}: preparation.compaction_strain_rate = {:g} 1/s with engine.dt = {:g} s "
                            "gives about {:.3g} steps per layer, more than {:g}: the preparation "
                            "would never end; raise the rate or the time step",
                            name, c.preparation.compaction_strain_rate, dt, compaction_steps, kMaxSteps));
}

// The box must hold the spheres: at least two of the largest across, and a generated sample
// (all layers at generation_solid_fraction) no taller than 50 box widths — the paper's is
// about twice as tall as wide; more spheres than that belong in a wider box.
void check_sample_shape(const LabConfig& c, const std::string& name) {
  const double d_max = c.assembly.psd.d_max_m();
  const double width = std::min(c.assembly.box_x, c.assembly.box_y);
  if (width < 2.0 * d_max)
    throw Error(fmt::format("{}: the box ({:g} x {:g} m) is narrower than two of the largest "
                            "spheres (d = {:g} m): widen assembly.box_x and assembly.box_y",
                            name, c.assembly.box_x, c.assembly.box_y, d_max));
  const double d_min = c.assembly.psd.d_min_m();
  const double d_mean = 0.5 * (d_min + d_max);
  const double solids = static_cast<double>(c.assembly.n_particles) * std::numbers::pi / 6.0 *
                        d_mean * d_mean * d_mean;
  const double height = solids / (c.preparation.generation_solid_fraction * c.assembly.box_x *
                                  c.assembly.box_y);
  if (height > 50.0 * std::max(c.assembly.box_x, c.assembly.box_y))
    throw Error(fmt::format("{}: assembly.n_particles = {} spheres in a {:g} x {:g} m box would be "
                            "generated about {:.3g} m tall, more than 50 box widths: widen the "
                            "box or use fewer spheres",
                            name, c.assembly.n_particles, c.assembly.box_x, c.assembly.box_y, height));
}
}  // namespace

LabConfig read_lab_config(const toml::table& root, const std::string& name) {
  LabConfig c;
  io::TomlSection t(root, "", name, &c.resolved);
  c.title = t.string("title", c.title, {}, {"", "a name for the run"});
  c.seed = static_cast<std::uint64_t>(
      t.integer("seed", 1, 0, (1L << 62), {"-", "random seed (particle sizes and positions)"}));
  {
    io::TomlSection s = t.table("assembly");
    read_assembly(s, c.assembly);
  }
  {
    io::TomlSection s = t.table("model");
    contact::ModelParams paper;  // E 100 MPa, ξ 1.5, μ 0.5, ζ_c 2.1, no dashpots
    paper.beta = 0.3;
    c.model = io::read_model(s, paper);
  }
  {
    io::TomlSection s = t.table("wall");
    c.wall = io::read_wall_model(s);
  }
  {
    io::TomlSection s = t.table("engine");
    read_engine(s, c.engine);
  }
  {
    io::TomlSection s = t.table("preparation");
    read_preparation(s, c.preparation);
  }
  {
    io::TomlSection s = t.table("isotropic");
    read_isotropic(s, c.isotropic);
  }
  {
    io::TomlSection s = t.table("shear");
    read_shear(s, c.shear);
  }
  {
    io::TomlSection s = t.table("output");
    read_output(s, c.output);
  }
  t.finish();
  // Consistency across tables.
  const long layers = static_cast<long>(c.preparation.void_ratios.size());
  if (c.assembly.n_particles < layers)
    throw Error(fmt::format("{}: assembly.n_particles = {} is fewer than the {} layers of "
                            "preparation.void_ratios",
                            name, c.assembly.n_particles, layers));
  check_run_length(c, name);
  check_sample_shape(c, name);
  for (double s : c.output.snapshot_strains)
    if (s > c.shear.final_strain)
      throw Error(fmt::format("{}: output.snapshot_strains has {:g}, beyond shear.final_strain "
                              "= {:g}",
                              name, s, c.shear.final_strain));
  return c;
}

LabConfig read_lab_config_file(const std::string& path) {
  return read_lab_config(io::parse_toml_file(path), path);
}

LabConfig read_lab_config_text(const std::string& text, const std::string& name) {
  return read_lab_config(io::parse_toml_string(text, name), name);
}

LabConfig default_lab_config() { return read_lab_config_text("", "(defaults)"); }

const char* embedded_default_test() {
  return R"(# granlab's embedded default test: a scale model of the paper's dense CTC test
# (beta = 0.3, sigma3 = 100 kPa, e_ini = 0.65) with 2000 instead of 10,000 spheres in a box
# scaled to keep the paper's particle size and aspect ratio, sheared ten times faster than the
# paper (inertial number below 1e-3). Everything not given here has the paper's value.
title = "embedded default: dense CTC, beta = 0.3, sigma3 = 100 kPa, 2000 spheres"
seed = 1

[assembly]
n_particles = 2000
box_x = 2.047e-3       # 3.5 mm x (2000/10000)^(1/3)
box_y = 2.047e-3

[model]
beta = 0.3

[preparation]
sample = "dense"

[isotropic]
sigma3 = 100e3

[shear]
test = "ctc"
strain_rate = 1.667e-4  # 10 x the paper's 0.1 %/min
final_strain = 0.35
)";
}

}  // namespace granlab::lab
