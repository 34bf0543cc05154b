#include "cli/progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace gd {

using Clock = std::chrono::steady_clock;

Progress::Progress(std::string what, long total)
    : what_(std::move(what)), total_(total), tty_(isatty(fileno(stderr))), t0_(Clock::now()),
      last_(t0_) {}

double Progress::elapsed() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

void Progress::update(long done, const std::string& status) {
  if (start_done_ < 0) {  // the first call sets the origin: a resumed job starts part way
    start_done_ = done;
    next_log_ = done + std::max(1L, total_ / 10);
    t0_ = last_ = Clock::now();
    if (done < total_) return;
  }
  const auto now = Clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_).count();
  const bool end = done >= total_;
  if (tty_ ? (since_draw < 0.25 && !end) : (done < next_log_ && since_draw < 60 && !end)) return;
  last_ = now;
  next_log_ = done + std::max(1L, total_ / 10);
  const double el = elapsed();
  const double rate = el > 0 ? double(done - start_done_) / el : 0.0;
  const double eta = rate > 0 ? double(total_ - done) / rate : 0.0;
  const std::string line = fmt::format("{} {:>10}/{} {:5.1f}%  {:8.0f}/s  ETA {:>7.0f} s{}{}", what_,
                                       done, total_, 100.0 * double(done) / double(total_), rate,
                                       eta, status.empty() ? "" : "  ", status);
  if (tty_) {
    fmt::print(stderr, "\r{}\x1b[K", line);
    drawn_ = true;
  } else {
    fmt::print(stderr, "{}\n", line);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (tty_ && drawn_) fmt::print(stderr, "\n");
  drawn_ = false;
}

}  // namespace gd
