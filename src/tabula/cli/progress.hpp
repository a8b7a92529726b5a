// A progress bar on one line of a terminal: "[#####.....]  12/100  12 %  ~ 1 min 05 s left",
// redrawn in place (carriage return), at most every `min_interval` (~10 times a second by
// default), and ended by a newline. Shown only when enabled (by default: when stderr is a
// terminal), so that a redirected stderr gets nothing. update() may be called from several
// threads.
#pragma once

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace tabula::cli {

/// Redraws at most this often: about 10 times a second, fast enough to look live.
inline constexpr std::chrono::milliseconds kProgressInterval{100};

/// True when stderr is a terminal (isatty).
bool stderr_is_terminal();

class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;

  /// `total` steps (tables); `label` is written before the bar. Disabled: does nothing at all.
  ProgressBar(std::ostream& out, int total, std::string label, bool enabled,
              std::chrono::milliseconds min_interval = kProgressInterval);
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar();  ///< finish()

  /// `done` of the total steps are finished: redraws if the last redraw is older than the
  /// interval (always for the last step).
  void update(int done);
  /// Ends the line (once; nothing if nothing was drawn).
  void finish();

  /// The line for `done` steps after `elapsed_s` seconds (no carriage return): the estimate of
  /// the time left is elapsed / done · (total − done), none before the first step is done.
  std::string line(int done, double elapsed_s) const;

 private:
  std::ostream& out_;
  int total_;
  std::string label_;
  bool enabled_;
  std::chrono::milliseconds min_interval_;
  Clock::time_point start_;
  Clock::time_point last_draw_{};
  bool drawn_ = false;
  bool finished_ = false;
  std::size_t last_width_ = 0;
  std::mutex mutex_;
};

/// "0.4 s", "12 s", "3 min 05 s", "2 h 03 min": a duration as people read it.
std::string readable_duration(double seconds);

}  // namespace tabula::cli
