#pragma once
// What the preparation stages take (prepare_ucm and vertical_stage, docs/lab.md): everything
// that decides the prepared sample, gathered from the test's config into one struct. The
// stages read their settings from it and from nothing else, so its text (preparation_text)
// names exactly what a prepared sample depends on; a campaign shares one preparation between
// the runs whose texts are equal (runs/campaign.hpp).

#include <cstdint>
#include <string>

#include "contact/model.hpp"
#include "engine/config.hpp"
#include "lab/lab_config.hpp"

namespace granlab::lab {

struct PreparationInputs {
  std::uint64_t seed = 1;          // particle sizes and positions
  AssemblyConfig assembly;         // number of spheres, box, density, size distribution
  PreparationConfig preparation;   // layers, compaction, vertical stress, equilibrium, relaxation
  double vertical_stress_tolerance = 0.0;  // isotropic.stress_tolerance: the vertical stage's
                                           // servo criterion
  contact::ModelParams model;      // the preparation's law (preparation_model)
  contact::WallModel wall;
  EngineSettings engine;           // its `threads` is not an input: the same bits at any count
};

// The preparation's law: β = 0 and the preparation friction (docs/lab.md, "Under-compaction
// layers"), with the test's E, ξ, c_n and c_s. The parameters that act only through the disc
// radius R = β r̄ (ζ_c, rolling, twisting, equal_stiffness) have no effect at β = 0 and keep
// their defaults, so tests differing only in them share a preparation.
contact::ModelParams preparation_model(const LabConfig& cfg);

PreparationInputs preparation_inputs(const LabConfig& cfg);

// The engine settings of the preparation: its model, and its relaxation (preparation.relaxation:
// "fire" = FIRE with no local damping, "damping" = the test's α).
engine::SimulationConfig preparation_engine_config(const PreparationInputs& in);

// Every input, one "key = value" line each (config key names; the law as preparation_model.*),
// in the order of the struct. Each struct is taken apart field by field, so a field added to
// any of them does not compile until it is written here.
std::string preparation_text(const PreparationInputs& in);

}  // namespace granlab::lab
