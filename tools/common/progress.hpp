// Progress of a long batch, sweep or chaos campaign on the terminal: done/total, rate and time
// left on one line of stderr, redrawn at most four times a second. Shown when stderr is a
// terminal (or asked for with --progress), never with --quiet: a pipe or a log file stays
// clean.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>

namespace singletrack {

inline bool stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

// "  37/120 runs  4.2/s  0:19 left" (no time left before the first is done).
inline std::string progress_line(std::size_t done, std::size_t total, double elapsed_s,
                                 const std::string& what) {
  char buf[160];
  const double rate = elapsed_s > 0 ? double(done) / elapsed_s : 0.0;
  int n = std::snprintf(buf, sizeof buf, "  %zu/%zu %s  %.3g/s", done, total, what.c_str(), rate);
  if (done > 0 && done < total && rate > 0) {
    const long left = std::lround(double(total - done) / rate);
    std::snprintf(buf + n, sizeof buf - std::size_t(n), "  %ld:%02ld left", left / 60, left % 60);
  }
  return buf;
}

class ProgressMeter {
 public:
  ProgressMeter(std::size_t total, std::string what, bool shown)
      : total_(total), what_(std::move(what)), shown_(shown && total > 0) {}
  ~ProgressMeter() { finish(); }
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  // One more done (any thread).
  void done_one() {
    if (!shown_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const auto now = Clock::now();
    if (done_ < total_ && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    std::cerr << '\r' << progress_line(done_, total_, seconds(now), what_) << "\x1b[K"
              << std::flush;
  }
  // Ends the line (once).
  void finish() {
    if (!shown_ || finished_) return;
    finished_ = true;
    std::cerr << '\n' << std::flush;
  }

 private:
  using Clock = std::chrono::steady_clock;
  double seconds(Clock::time_point t) const {
    return std::chrono::duration<double>(t - start_).count();
  }
  std::size_t total_, done_ = 0;
  std::string what_;
  bool shown_, finished_ = false;
  std::mutex mutex_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
};

}  // namespace singletrack
