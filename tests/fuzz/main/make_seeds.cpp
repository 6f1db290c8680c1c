// fuzz_seeds DIR: what scripts/fuzz.sh gives the fuzzers beside the committed seeds, made from
// this build — a real small checkpoint in DIR/checkpoint/ and its payload in
// DIR/checkpoint_payload/, and DIR/toml.dict, a libFuzzer dictionary of the config's tables,
// keys (plain and dotted, as campaigns write them) and allowed words, for the TOML targets.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "lab/lab_config.hpp"
#include "targets.hpp"

namespace {

// A dictionary entry: the bytes in double quotes, '"' and '\' escaped.
std::string entry(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[1];
  const auto put = [&](const char* target, const char* name, const std::string& bytes) {
    fs::create_directories(dir / target);
    std::ofstream(dir / target / name, std::ios::binary) << bytes;
  };
  put("checkpoint", "seed.state", granlab::fuzz::seed_checkpoint());
  put("checkpoint_payload", "seed.payload", granlab::fuzz::seed_checkpoint_payload());

  std::set<std::string> words{"[", "]", "[[", "]]", "=", "\"", "'", "{", "}", ",", ".", "#",
                              "true", "false", "inf", "nan", "-0.0", "1e308", "5e-324",
                              "9223372036854775807", "[campaign]", "[matrix]", "[[variant]]",
                              "base", "name", "jobs", "threads_per_job", "set", "from_state",
                              "file", "ctc_dense.toml", "prepared.state"};
  const granlab::lab::LabConfig defaults = granlab::lab::default_lab_config();
  for (const auto& e : defaults.resolved.entries()) {
    words.insert(e.key);
    if (!e.table.empty()) {
      words.insert("[" + e.table + "]");
      words.insert(e.table + "." + e.key);
    }
  }
  for (const char* w : {"dense", "loose", "custom", "ctc", "psc", "uniform", "table", "fire", "damping"})
    words.insert(std::string("\"") + w + "\"");
  std::ofstream dict(dir / "toml.dict");
  for (const auto& w : words) dict << entry(w);
  return 0;
}
