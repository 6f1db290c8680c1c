#include "lab/lab_session.hpp"

#include <omp.h>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace granlab::lab {

LabSession::LabSession(LabConfig cfg) : cfg_(std::move(cfg)) {}

engine::Simulation& LabSession::sim() {
  if (!sim_) throw Error("internal: the lab has no simulation yet");
  return *sim_;
}
const engine::Simulation& LabSession::sim() const {
  if (!sim_) throw Error("internal: the lab has no simulation yet");
  return *sim_;
}

void LabSession::set_simulation(engine::Simulation s) {
  sim_ = std::make_unique<engine::Simulation>(std::move(s));
  sim_->set_warning_handler([this](const std::string& m) { warn(m); });
  // Never slower than one thread on a shared machine (engine/thread_governor.hpp).
  sim_->set_thread_governor(omp_get_max_threads());
}

void LabSession::advance(const std::string& stage, std::int64_t n) {
  const std::int64_t every = cfg_.output.history_step_interval;
  while (n > 0) {
    const std::int64_t to_row = every - sim().step_count() % every;
    const std::int64_t chunk = std::min(n, to_row);
    sim().step(chunk);
    n -= chunk;
    if (sim().step_count() % every == 0) emit_row(stage);
  }
}

SampleState LabSession::emit_row(const std::string& stage) {
  SampleState s = measure(sim(), reference);
  if (on_row) on_row(stage, s);
  return s;
}

void LabSession::warn(const std::string& message) {
  warnings.push_back(message);
  if (on_warning) on_warning(message);
}

bool LabSession::enter_stage(const std::string& name) {
  const auto now = std::chrono::steady_clock::now();
  if (resuming(name)) {
    cursor.resume = false;
    cursor.started = now;
    return true;
  }
  cursor = StageCursor{};
  cursor.stage = name;
  cursor.step0 = has_simulation() ? sim().step_count() : 0;
  cursor.started = now;
  return false;
}

double LabSession::stage_seconds() const {
  return cursor.seconds_before +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - cursor.started).count();
}

void LabSession::checkpoint_point(bool stage_start) {
  const int signal = interrupt_signal();
  const auto now = std::chrono::steady_clock::now();
  const std::int64_t step = sim().step_count();
  const OutputConfig& o = cfg_.output;
  const bool by_steps = o.checkpoint_steps > 0 && last_checkpoint_step_ >= 0 &&
                        step - last_checkpoint_step_ >= o.checkpoint_steps;
  const bool by_time = o.checkpoint_minutes > 0 &&
                       now - last_checkpoint_time_ >=
                           std::chrono::duration<double>(60.0 * o.checkpoint_minutes);
  // (a checkpoint of this very step is already written, unless the stage begins here)
  if (on_checkpoint && (stage_start || ((signal != 0 || by_steps || by_time) &&
                                        step != last_checkpoint_step_)))
    checkpoint_written(step, on_checkpoint());
  if (signal == 0) return;
  throw interrupted_error(step == last_checkpoint_step_
                              ? fmt::format("at step {} ({}); its checkpoint is {}", step,
                                            cursor.stage, last_checkpoint_file_)
                              : fmt::format("at step {} ({})", step, cursor.stage));
}

void LabSession::checkpoint_written(std::int64_t step, std::string file) {
  last_checkpoint_step_ = step;
  last_checkpoint_file_ = std::move(file);
  last_checkpoint_time_ = std::chrono::steady_clock::now();
}

}  // namespace granlab::lab
