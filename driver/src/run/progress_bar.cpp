#include "driver/run/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>

namespace slammot::driver {

ProgressBar::ProgressBar(std::string label, std::string unit, bool enabled, std::FILE* out)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      enabled_(enabled),
      out_(out),
      tty_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressBar::update(int done, int total) {
  if (!enabled_) return;
  done_ = done;
  total_ = std::max(total, 1);
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && done_ < total_) return;
    last_draw_ = now;
    draw();
  } else {
    const int decile = std::min(10, done_ * 10 / total_);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    draw();
  }
}

void ProgressBar::draw() {
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double frac = std::min(1.0, static_cast<double>(done_) / total_);
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth);
  const double fps = elapsed_s > 0 ? done_ / elapsed_s : 0.0;
  const double eta_s = fps > 0 ? (total_ - done_) / fps : 0.0;
  std::fprintf(out_, "%s%s [%s%s] %d/%d %s %5.1f s (%.2f/s, eta %.0f s)%s", tty_ ? "\r" : "",
               label_.c_str(), std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done_, total_, unit_.c_str(), elapsed_s,
               fps, std::max(0.0, eta_s), tty_ ? "\x1b[K" : "\n");
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!enabled_ || !drawn_) return;
  if (tty_) {
    draw();
    std::fputc('\n', out_);
  } else if (last_decile_ < 10) {
    draw();
  }
  std::fflush(out_);
}

}  // namespace slammot::driver
