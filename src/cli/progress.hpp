// src/cli/progress.hpp: progress of a long job. On a terminal, one line redrawn a few
// times a second (rate, ETA, a job-specific status); otherwise a plain log line every
// tenth of the job or every minute, whichever comes first.
#pragma once
#include <chrono>
#include <string>

namespace gd {

class Progress {
 public:
  Progress(std::string what, long total);
  // `done` out of the total; `status` is appended to the line (e.g. "v_x = 0.012").
  void update(long done, const std::string& status = {});
  void finish();  // ends the terminal line
  double elapsed() const;

 private:
  std::string what_;
  long total_, start_done_ = -1;
  bool tty_;
  std::chrono::steady_clock::time_point t0_, last_;
  long next_log_ = 0;
  bool drawn_ = false;
};

}  // namespace gd
