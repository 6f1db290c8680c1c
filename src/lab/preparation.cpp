#include "lab/preparation.hpp"

#include <fmt/format.h>

#include <vector>

namespace granlab::lab {

namespace {

// "key = value" lines, values as TOML literals (doubles in their shortest exact form).
struct Lines {
  std::string text;

  void add(const std::string& key, const std::string& literal) {
    text += key + " = " + literal + "\n";
  }
  void number(const std::string& key, double v) { add(key, fmt::format("{}", v)); }
  void integer(const std::string& key, long long v) { add(key, fmt::format("{}", v)); }
  void flag(const std::string& key, bool v) { add(key, v ? "true" : "false"); }
  void string(const std::string& key, const std::string& v) { add(key, fmt::format("\"{}\"", v)); }
  void numbers(const std::string& key, const std::vector<double>& v) {
    add(key, fmt::format("[{}]", fmt::join(v, ", ")));
  }
};

void write_psd(Lines& out, const Psd& psd) {
  if (!psd.is_table()) {
    out.add("assembly.psd.kind", "\"uniform\"");
    out.number("assembly.psd.d_min", psd.d_min_m());
    out.number("assembly.psd.d_max", psd.d_max_m());
    return;
  }
  std::vector<double> d, f;
  for (const auto& row : psd.rows()) {
    d.push_back(row.diameter_m);
    f.push_back(row.percent_finer);
  }
  out.add("assembly.psd.kind", "\"table\"");
  out.numbers("assembly.psd.diameters", d);
  out.numbers("assembly.psd.percent_finer", f);
}

}  // namespace

contact::ModelParams preparation_model(const LabConfig& cfg) {
  contact::ModelParams m;
  m.E = cfg.model.E;
  m.xi = cfg.model.xi;
  m.c_n = cfg.model.c_n;
  m.c_s = cfg.model.c_s;
  m.beta = 0.0;  // β = 0 during preparation (docs/lab.md, "Under-compaction layers")
  m.mu = cfg.preparation.mu;
  return m;
}

PreparationInputs preparation_inputs(const LabConfig& cfg) {
  PreparationInputs in;
  in.seed = cfg.seed;
  in.assembly = cfg.assembly;
  in.preparation = cfg.preparation;
  in.vertical_stress_tolerance = cfg.isotropic.stress_tolerance;
  in.model = preparation_model(cfg);
  in.wall = cfg.wall;
  in.engine = cfg.engine;
  return in;
}

engine::SimulationConfig preparation_engine_config(const PreparationInputs& in) {
  engine::SimulationConfig e;
  e.dt = in.engine.dt;
  e.local_damping = in.engine.local_damping;
  e.model = in.model;
  e.wall_model = in.wall;
  e.skin = in.engine.skin;
  e.dt_policy = in.engine.refuse_unstable_dt ? engine::TimeStepPolicy::refuse
                                             : engine::TimeStepPolicy::warn;
  e.servo.relaxation = in.engine.servo_relaxation;
  e.servo.max_speed = in.engine.servo_max_speed;
  if (in.preparation.relaxation == "fire") {
    e.local_damping = 0.0;
    e.fire.enabled = true;
  }
  return e;
}

std::string preparation_text(const PreparationInputs& in) {
  Lines out;
  const auto& [seed, assembly, preparation, vertical_stress_tolerance, model, wall, engine] = in;
  out.integer("seed", static_cast<long long>(seed));
  {
    const auto& [n_particles, box_x, box_y, density, psd] = assembly;
    out.integer("assembly.n_particles", n_particles);
    out.number("assembly.box_x", box_x);
    out.number("assembly.box_y", box_y);
    out.number("assembly.density", density);
    write_psd(out, psd);
  }
  {
    const auto& [sample, void_ratios, mu, generation_solid_fraction, compaction_strain_rate,
                 vertical_stress, equilibrium_ratio, equilibrium_motion, equilibrium_max_steps,
                 relaxation] = preparation;
    out.string("preparation.sample", sample);
    out.numbers("preparation.void_ratios", void_ratios);
    out.number("preparation.mu", mu);
    out.number("preparation.generation_solid_fraction", generation_solid_fraction);
    out.number("preparation.compaction_strain_rate", compaction_strain_rate);
    out.number("preparation.vertical_stress", vertical_stress);
    out.number("preparation.equilibrium_ratio", equilibrium_ratio);
    out.number("preparation.equilibrium_motion", equilibrium_motion);
    out.integer("preparation.equilibrium_max_steps", equilibrium_max_steps);
    out.string("preparation.relaxation", relaxation);
  }
  out.number("isotropic.stress_tolerance", vertical_stress_tolerance);
  {
    // (padding: the explicit padding bytes, no value)
    const auto& [E, xi, mu, beta, zeta_c, c_n, c_s, rolling, twisting, equal_stiffness, padding] =
        model;
    out.number("preparation_model.E", E);
    out.number("preparation_model.xi", xi);
    out.number("preparation_model.mu", mu);
    out.number("preparation_model.beta", beta);
    out.number("preparation_model.zeta_c", zeta_c);
    out.number("preparation_model.c_n", c_n);
    out.number("preparation_model.c_s", c_s);
    out.flag("preparation_model.rolling", rolling);
    out.flag("preparation_model.twisting", twisting);
    out.flag("preparation_model.equal_stiffness", equal_stiffness);
  }
  {
    const auto& [K_n, mu, rolling, twisting, padding] = wall;
    out.number("wall.K_n", K_n);
    out.number("wall.mu", mu);
    out.flag("wall.rolling", rolling);
    out.flag("wall.twisting", twisting);
  }
  {
    [[maybe_unused]] const auto& [dt, local_damping, skin, threads, refuse_unstable_dt,
                                  servo_relaxation, servo_max_speed] = engine;
    out.number("engine.dt", dt);
    out.number("engine.local_damping", local_damping);
    out.number("engine.skin", skin);
    // threads: not an input (the engine gives the same bits at any thread count)
    out.flag("engine.refuse_unstable_dt", refuse_unstable_dt);
    out.number("engine.servo_relaxation", servo_relaxation);
    out.number("engine.servo_max_speed", servo_max_speed);
  }
  return out.text;
}

}  // namespace granlab::lab
