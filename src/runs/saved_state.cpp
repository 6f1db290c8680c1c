#include "runs/saved_state.hpp"

#include <fmt/format.h>

#include <map>
#include <sstream>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/stage_names.hpp"
#include "lab/preparation.hpp"

namespace granlab::runs {

namespace stage_names = io::stage_names;

namespace {

// "key = value" lines in order (the label's first line is the stage).
std::vector<std::pair<std::string, std::string>> label_lines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    out.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  return out;
}

std::string unquoted(const std::string& v) {
  return v.size() >= 2 && v.front() == '"' && v.back() == '"' ? v.substr(1, v.size() - 2) : v;
}

}  // namespace

std::string state_label(const std::string& stage, const lab::LabConfig& cfg) {
  std::string out = fmt::format("stage = \"{}\"\n", stage);
  out += lab::preparation_text(lab::preparation_inputs(cfg));
  if (stage == stage_names::isotropic)
    for (const io::ConfigEntry& e : cfg.resolved.entries())
      if (e.table == "isotropic" || e.table == "model")
        out += fmt::format("{}.{} = {}\n", e.table, e.key, e.value);
  return out;
}

void save_lab_state(const engine::Simulation& sim, const std::string& file, const std::string& stage,
                    const lab::LabConfig& cfg) {
  sim.save(file, state_label(stage, cfg));
}

namespace {

// The label's lines of a saved lab state and its stage (one read of the file).
struct SavedLabel {
  std::vector<std::pair<std::string, std::string>> lines;
  std::string stage;
};

SavedLabel read_saved_label(const std::string& state_file) {
  SavedLabel out;
  try {
    out.lines = label_lines(engine::read_checkpoint_label(state_file));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: not a saved lab state ({})", state_file, e.what()));
  }
  if (!out.lines.empty() && out.lines.front().first == "stage") out.stage = unquoted(out.lines.front().second);
  if (out.stage != stage_names::prepared && out.stage != stage_names::isotropic)
    throw Error(fmt::format("{}: a granlab checkpoint, but not a saved lab state (it names no stage "
                            "'{}' or '{}')",
                            state_file, stage_names::prepared, stage_names::isotropic));
  return out;
}

}  // namespace

std::string saved_state_stage(const std::string& state_file) { return read_saved_label(state_file).stage; }

Restart check_restart(const std::string& state_file, const lab::LabConfig& cfg) {
  Restart r;
  const SavedLabel label = read_saved_label(state_file);
  r.stage = label.stage;
  const auto& saved = label.lines;
  const auto wanted = label_lines(state_label(r.stage, cfg));
  std::map<std::string, std::string> config(wanted.begin(), wanted.end());
  std::map<std::string, std::string> state(saved.begin(), saved.end());
  auto refuse = [&](const std::string& key, const std::string& in_state, const std::string& in_config) {
    throw Error(fmt::format(
        "--from {}: the {} state was made with {} = {}, but the config has {} = {}; the state "
        "fixes this input: run with the config it was made with, or start from an earlier state "
        "(or afresh)",
        state_file, r.stage, key, in_state, key, in_config));
  };
  for (const auto& [key, value] : saved) {
    const auto it = config.find(key);
    const std::string in_config = it == config.end() ? "(no such key)" : it->second;
    if (in_config == value) continue;
    if (r.stage == stage_names::isotropic && key.starts_with("model.") && it != config.end())
      r.applied.push_back(fmt::format("{}: {} -> {}", key, value, in_config));
    else
      refuse(key, value, in_config);
  }
  for (const auto& [key, value] : wanted)
    if (!state.contains(key)) refuse(key, "(no such key)", value);
  return r;
}

}  // namespace granlab::runs
