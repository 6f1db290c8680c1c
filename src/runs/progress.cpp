#include "runs/progress.hpp"

#include <cmath>
#include <fmt/format.h>
#include <unistd.h>

namespace granlab::runs {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

void ProgressLine::update(const std::string& stage, double fraction, const std::string& status,
                          std::int64_t steps) {
  const auto now = clock::now();
  if (!started_ || stage != stage_) {
    stage_ = stage;
    stage_start_ = now;
    if (!started_) {
      last_rate_time_ = now;
      last_rate_steps_ = steps;
    }
    started_ = true;
  }
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (since_print < interval_s_) return;
  const double dt_rate = std::chrono::duration<double>(now - last_rate_time_).count();
  if (dt_rate > 0) rate_ = static_cast<double>(steps - last_rate_steps_) / dt_rate;
  last_rate_time_ = now;
  last_rate_steps_ = steps;
  last_print_ = now;
  const double in_stage = std::chrono::duration<double>(now - stage_start_).count();
  std::string eta = "?";
  if (std::isfinite(fraction) && fraction > 1e-6)
    eta = format_duration(in_stage / fraction * (1.0 - fraction));
  const std::string pct = std::isfinite(fraction) ? fmt::format("{:5.1f} %", 100 * fraction) : "  ?  ";
  const std::string line = fmt::format("[{}] {} | {} | {:.0f} steps/s | stage left {}", stage,
                                       pct, status, rate_, eta);
  if (isatty(fileno(out_))) {
    std::fprintf(out_, "\r\033[K%s", line.c_str());
    open_line_ = true;
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

void ProgressLine::message(const std::string& text) {
  finish();
  std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

void ProgressLine::finish() {
  if (open_line_) std::fprintf(out_, "\n");
  open_line_ = false;
}

}  // namespace granlab::runs
