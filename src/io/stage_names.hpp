#pragma once
// The names of a test's stages as the files of a run folder write them (docs/outputs.md): the
// `stage` column of history.csv, the keys of summary.json's "stages", the stage in the label
// of a saved state (runs/saved_state.hpp), `granlab run --stop-after` and summary.json's
// "stopped_after". Every writer and reader takes them from here.

#include <cstddef>
#include <string>

namespace granlab::io::stage_names {

// The stages in the order a test runs them (history.csv rows and summary.json "stages").
inline std::string layer(std::size_t k) { return "layer" + std::to_string(k); }  // UCM layer k ≥ 1
inline constexpr char vertical[] = "vertical";        // the vertical stress after the layers
inline constexpr char alternation[] = "alternation";  // the test's β and μ assigned (no rows)
inline constexpr char isotropic[] = "isotropic";      // isotropic compression to σ3
inline constexpr char shear[] = "shear";              // CTC or PSC
inline constexpr char restored[] = "restored";        // a run started from a saved state (no rows)

// The saved states of a run folder (<name>.state, its stage in its label): `prepared`, the
// sample after the vertical stage, and `isotropic`, after isotropic compression.
inline constexpr char prepared[] = "prepared";

}  // namespace granlab::io::stage_names
