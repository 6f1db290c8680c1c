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
    if (interrupt_signal() != 0)
      throw interrupted_error(fmt::format("at step {} ({})", sim().step_count(), stage));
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

}  // namespace granlab::lab
