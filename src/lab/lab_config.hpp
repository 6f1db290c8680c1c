#pragma once
// The configuration of one virtual-laboratory test (docs/lab.md, "Assembly" to "Shearing"):
// assembly, contact model, preparation (UCM), isotropic compression, shearing (CTC or PSC) and
// outputs. Every key has the paper's value as its default; read_lab_config refuses unknown keys,
// wrong types, out-of-range and inconsistent values before any work starts.

#include <cstdint>
#include <string>
#include <vector>

#include "contact/model.hpp"
#include "io/toml_section.hpp"
#include "lab/psd.hpp"

namespace granlab::lab {

struct AssemblyConfig {
  long n_particles = 10000;                   // spheres
  double box_x = 3.5e-3, box_y = 3.5e-3;      // lateral box size [m]
  double density = 2.655e13;                  // [kg/m³] (2655 scaled by 1e10)
  Psd psd;                                    // diameters
};

struct EngineSettings {
  double dt = 1.32e-2;          // [s]
  double local_damping = 0.7;   // α [-]
  double skin = 0.0;            // Verlet skin [m]; 0 = 0.1 mean diameter
  long threads = 0;             // OpenMP threads; 0 = all cores
  bool refuse_unstable_dt = true;
  double servo_relaxation = 0.5;  // α_relax of the wall servo [-]
  double servo_max_speed = 0.0;   // [m/s]; 0 = engine default
};

struct PreparationConfig {
  std::string sample = "dense";          // "dense", "loose" or "custom" (sets the defaults below)
  std::vector<double> void_ratios;       // target e after each layer (its size = the layer count)
  double mu = 0.0;                       // friction during preparation [-]
  double generation_solid_fraction = 0.3;  // each new layer is generated at this solid fraction
  double compaction_strain_rate = 1e-2;  // top-wall speed / current height while compacting [1/s]
  double vertical_stress = 50e3;         // the vertical stage after the layers [Pa]
  double equilibrium_ratio = 1e-2;       // unbalanced-force ratio for equilibrium [-]
  double equilibrium_motion = 1e-6;      // and mean particle motion per step / d̄ below this [-]
  long equilibrium_max_steps = 200000;   // per equilibrium phase
  std::string relaxation = "fire";       // how the preparation relaxes: "fire" or "damping"
};

struct IsotropicConfig {
  double sigma3 = 100e3;             // [Pa]
  double stress_tolerance = 0.01;    // |σ − σ3|/σ3 on every wall [-]
  double equilibrium_ratio = 1e-2;   // unbalanced-force ratio [-]
  double equilibrium_motion = 1e-6;  // mean particle motion per step / d̄ [-]
  long max_steps = 400000;
};

struct ShearConfig {
  std::string test = "ctc";          // "ctc" or "psc"
  double strain_rate = 1.0e-3 / 60;  // axial engineering strain rate [1/s] (0.1 %/min)
  double final_strain = 0.35;        // axial strain at the end [-]
};

struct OutputConfig {
  double history_strain_interval = 0.0025;  // a history row every this much axial strain [-]
  long history_step_interval = 2000;        // a history row every this many steps (before shear)
  std::vector<double> snapshot_strains{0.0, 0.05, 0.1, 0.2, 0.35};  // VTU snapshots during shear
  bool snapshots = true;
  bool figures = true;
  double progress_seconds = 2.0;             // progress line every this many seconds
  double checkpoint_minutes = 10.0;          // a checkpoint every this much wall clock (0: none)
  long checkpoint_steps = 0;                 // a checkpoint every this many steps (0: none)
};

struct LabConfig {
  std::string title = "CTC, dense sample, beta = 0.3, sigma3 = 100 kPa";
  std::uint64_t seed = 1;
  AssemblyConfig assembly;
  contact::ModelParams model;   // the test's law (β, μ assigned after preparation)
  contact::WallModel wall;
  EngineSettings engine;
  PreparationConfig preparation;
  IsotropicConfig isotropic;
  ShearConfig shear;
  OutputConfig output;
  io::ConfigLog resolved;       // every key with the value in force
};

// Read a config from TOML text (`name` labels messages). Throws granlab::Error.
LabConfig read_lab_config(const toml::table& root, const std::string& name);
LabConfig read_lab_config_file(const std::string& path);
LabConfig read_lab_config_text(const std::string& text, const std::string& name);
// The defaults (an empty file), with their documentation in `resolved`.
LabConfig default_lab_config();

// The UCM presets (docs/lab.md, "Under-compaction layers").
std::vector<double> preset_void_ratios(const std::string& sample);
double preset_preparation_friction(const std::string& sample);

// The embedded default test of `granlab run` with no file: a faithful scale model of the
// paper's dense CTC at β = 0.3, σ3 = 100 kPa, small enough for a few minutes on 2 cores.
const char* embedded_default_test();

}  // namespace granlab::lab
