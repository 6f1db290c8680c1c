#pragma once
// The fuzz entry points (docs/hardening.md): one function per input reader, called with the
// bytes of one input. Each returns 0 when the reader read the input or refused it with
// granlab::Error (the refusal every reader promises for bad input); anything else — another
// exception, which the function lets through, a crash, a sanitizer report, a hang or a huge
// allocation — is a finding. The same functions run under libFuzzer (main/fuzz_main.cpp, one
// executable per target) and in the regular suite (replay_test.cpp, over the seed corpus and
// every regression input).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace granlab::fuzz {

// The TOML config of one test (lab::read_lab_config_text); a config that reads must also read
// back from its resolved text (the run folder's config.toml) to the same resolved text.
int fuzz_config(const std::uint8_t* data, std::size_t size);
// A campaign (runs::read_campaign_text; its folder, of this process, holds a base config
// ctc_dense.toml and a prepared.state).
int fuzz_campaign(const std::uint8_t* data, std::size_t size);
// A benchmark packing file (io::read_packing).
int fuzz_packing(const std::uint8_t* data, std::size_t size);
// A loading-path CSV of the contact probe, read as a frame path and as a kinematic path.
int fuzz_probe_path(const std::uint8_t* data, std::size_t size);
// A whole checkpoint file (engine::read_checkpoint_label, engine::Simulation::restore).
int fuzz_checkpoint(const std::uint8_t* data, std::size_t size);
// The payload of a checkpoint: the input with a valid header (magic, version, size, checksum)
// put around it, so that what follows the header check is fuzzed.
int fuzz_checkpoint_payload(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;  // the folder under corpus/ and regressions/, and fuzz_<name>
  int (*entry)(const std::uint8_t*, std::size_t);
};
const std::vector<Target>& targets();

// A checkpoint file's header around `payload` (what engine::Simulation::save writes).
std::string checkpoint_with_header(const std::string& payload);
// The bytes of a real small checkpoint: a few spheres in a box with walls, with contacts, a
// servo wall and FIRE on, after some steps (the checkpoint targets' seed).
std::string seed_checkpoint();
// Its payload (the file without the header).
std::string seed_checkpoint_payload();

// The file the path-taking readers are given: one per process and kind (`tag`), under the
// temp folder (TMPDIR), named with the process id; rewritten with each input.
std::string scratch_file(const std::string& tag, const std::uint8_t* data, std::size_t size);
// An empty folder of this process under the temp folder.
std::string scratch_folder(const std::string& tag);

}  // namespace granlab::fuzz
