#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tabula::cli {
namespace {

/// Characters of the bar itself: short enough for an 80-column terminal with the counts.
constexpr int kBarWidth = 30;
constexpr double kSecondsPerMinute = 60, kSecondsPerHour = 3600;
/// Below this, tenths of a second are worth showing.
constexpr double kTenthsBelow_s = 10;

}  // namespace

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::string readable_duration(double seconds) {
  char text[64];
  seconds = std::max(0.0, seconds);
  if (seconds < kTenthsBelow_s) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else if (seconds < kSecondsPerMinute) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < kSecondsPerHour) {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / kSecondsPerMinute);
    std::snprintf(text, sizeof text, "%ld h %02ld min", m / 60, m % 60);
  }
  return text;
}

ProgressBar::ProgressBar(std::ostream& out, int total, std::string label, bool enabled,
                         std::chrono::milliseconds min_interval)
    : out_(out),
      total_(std::max(total, 0)),
      label_(std::move(label)),
      enabled_(enabled),
      min_interval_(min_interval),
      start_(Clock::now()) {}

ProgressBar::~ProgressBar() {
  try {
    finish();
  } catch (...) {  // a destructor must not throw; the line is only cosmetic
  }
}

std::string ProgressBar::line(int done, double elapsed_s) const {
  done = std::clamp(done, 0, total_);
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  std::string text = label_.empty() ? "" : label_ + " ";
  text += "[" + std::string(filled, '#') + std::string(kBarWidth - filled, '.') + "] ";
  char counts[64];
  std::snprintf(counts, sizeof counts, "%d/%d %3.0f %%", done, total_, 100 * fraction);
  text += counts;
  if (done >= total_) {
    text += "  " + readable_duration(elapsed_s);
  } else if (done > 0) {
    text += "  ~" + readable_duration(elapsed_s / done * (total_ - done)) + " left";
  }
  return text;
}

void ProgressBar::update(int done) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  const Clock::time_point now = Clock::now();
  if (drawn_ && done < total_ && now - last_draw_ < min_interval_) return;
  std::string text = line(done, std::chrono::duration<double>(now - start_).count());
  const std::size_t width = text.size();
  if (width < last_width_) text += std::string(last_width_ - width, ' ');  // erase the rest
  out_ << '\r' << text << std::flush;
  last_width_ = width;
  last_draw_ = now;
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (drawn_) out_ << '\n' << std::flush;
}

}  // namespace tabula::cli
