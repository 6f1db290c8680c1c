#pragma once
// The files of a run folder that the run driver (lab_run.hpp) writes from the engine's state:
// fabric.csv rows, psd.csv and the snapshots (docs/outputs.md).

#include <filesystem>
#include <map>
#include <vector>

#include "core/vec3.hpp"
#include "engine/simulation.hpp"
#include "io/history_csv.hpp"
#include "io/vtu_writer.hpp"
#include "lab/psd.hpp"

namespace granlab::runs {

// The columns of fabric.csv.
std::vector<io::Column> fabric_columns();

// The contact-normal roses (docs/measurements.md, "Fabric") of the current state, 8 rows: x–z
// and x–y planes × all, sliding, rolling, twisting; contacts within 2 d_max of a wall left out.
void write_fabric_rows(io::HistoryWriter& out, const engine::Simulation& sim, double eps_1);

// psd.csv: the generated assembly's % finer by weight (Fig. 9) beside the prescribed curve.
void write_psd(const std::filesystem::path& file, const engine::Simulation& sim, const lab::Psd& psd);

// Snapshot `index` (particles_NNN.vtu and .csv, box_NNN.vtu) into `dir`, displacements from
// `start` (positions at the start of shearing, by id); both files added to `pvd` at `strain`.
void write_snapshot(const std::filesystem::path& dir, int index, double strain,
                    const engine::Simulation& sim, const std::map<engine::ParticleId, Vec3>& start,
                    io::PvdCollection& pvd);

}  // namespace granlab::runs
