#pragma once
// The progress line of a long run: stage, how far it is, the step rate and the time left in
// the stage, printed at most every `interval` seconds.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace granlab::runs {

class ProgressLine {
 public:
  ProgressLine(std::FILE* out, double interval_s) : out_(out), interval_s_(interval_s) {}

  // stage name, fraction of the stage done in [0, 1] (NaN: unknown), a status, the step count
  void update(const std::string& stage, double fraction, const std::string& status,
              std::int64_t steps);
  void message(const std::string& text);  // a line of its own (warnings, stage ends)
  void finish();                          // end the current line

 private:
  using clock = std::chrono::steady_clock;
  std::FILE* out_;
  double interval_s_;
  std::string stage_;
  clock::time_point stage_start_{}, last_print_{}, last_rate_time_{};
  std::int64_t last_rate_steps_ = 0;
  double rate_ = 0.0;  // steps/s
  bool open_line_ = false;
  bool started_ = false;
};

// "1h02m", "3m07s", "12s"
std::string format_duration(double seconds);

}  // namespace granlab::runs
