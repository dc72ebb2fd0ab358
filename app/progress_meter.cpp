#include "progress_meter.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace whipple::app {
namespace {

/// A duration as "1h02m", "3m05s" or "12s".
std::string clock_text(double seconds) {
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

}  // namespace

ProgressMeter::ProgressMeter() : terminal_(::isatty(STDERR_FILENO) == 1) {}

void ProgressMeter::update(const study::StudyProgress& progress) {
  last_ = progress;
  const auto now = std::chrono::steady_clock::now();
  const auto interval = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (shown_ && now - last_shown_ < interval) return;
  last_shown_ = now;
  show(progress);
}

void ProgressMeter::finish() {
  if (last_.done_now == 0) return;
  show(last_);
  if (terminal_) std::fputc('\n', stderr);
}

void ProgressMeter::show(const study::StudyProgress& p) {
  shown_ = true;
  const double rate = p.seconds > 0 ? static_cast<double>(p.done_now) / p.seconds : 0.0;
  const std::string left = rate > 0 ? clock_text(static_cast<double>(p.total - p.done) / rate) : "?";
  const double fraction = p.total > 0 ? static_cast<double>(p.done) / static_cast<double>(p.total) : 1.0;
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r[%s%s] %ld/%ld rows  %.1f/s  %s left ", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), p.done, p.total, rate, left.c_str());
  } else {
    std::fprintf(stderr, "study: %ld/%ld rows (%.0f %%), %.1f rows/s, %s left\n", p.done, p.total, 100 * fraction, rate,
                 left.c_str());
  }
  std::fflush(stderr);
}

}  // namespace whipple::app
