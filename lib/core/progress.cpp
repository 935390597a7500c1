#include "core/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace foldkit {

namespace {
std::string format_seconds(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  long v = std::lround(s);
  char buf[32];
  if (v >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", v / 3600, (v / 60) % 60, v % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", v / 60, v % 60);
  return buf;
}
}  // namespace

Progress::Progress(std::string label, double total, bool quiet, double every_percent)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1.0),
      every_(every_percent),
      quiet_(quiet),
      tty_(::isatty(2) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (!finished_ && tty_ && !quiet_) std::fputc('\n', stderr);
}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double done, const std::string& status) {
  if (quiet_) return;
  double frac = std::fmin(1.0, std::fmax(0.0, done / total_));
  double pct = 100.0 * frac;
  auto now = std::chrono::steady_clock::now();
  double el = elapsed_seconds();
  double eta = frac > 0 ? el * (1.0 - frac) / frac : NAN;
  if (tty_) {
    if (std::chrono::duration<double>(now - last_draw_).count() < 0.2 && frac < 1.0) return;
    last_draw_ = now;
    int width = 30, filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar += std::string(width - filled, '.');
    std::fprintf(stderr, "\r%s [%s] %5.1f%% %s ETA %s \x1b[K", label_.c_str(), bar.c_str(), pct,
                 status.c_str(), format_seconds(eta).c_str());
  } else {
    if (last_report_ >= 0 && pct < last_report_ + every_ && frac < 1.0) return;
    last_report_ = std::floor(pct / every_) * every_;
    std::fprintf(stderr, "%s: %5.1f%% %s elapsed %s ETA %s\n", label_.c_str(), pct, status.c_str(),
                 format_seconds(el).c_str(), format_seconds(eta).c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(const std::string& status) {
  if (quiet_ || finished_) return;
  finished_ = true;
  if (tty_) std::fputc('\r', stderr);
  std::fprintf(stderr, "%s: done in %s %s%s\n", label_.c_str(),
               format_seconds(elapsed_seconds()).c_str(), status.c_str(), tty_ ? "\x1b[K" : "");
}

}  // namespace foldkit
