// Progress bar on stderr. On a terminal: one redrawn line with percentage,
// a free-text status (e.g. "GA 27.31, 2100 steps/s") and an ETA. Otherwise:
// one plain line each time another `every_percent` is done, so logs stay short.
// Silent under --quiet (pass quiet=true).
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

namespace foldkit {

class Progress {
 public:
  Progress(std::string label, double total, bool quiet, double every_percent = 5.0);
  ~Progress();
  void update(double done, const std::string& status = "");
  void finish(const std::string& status = "");
  double elapsed_seconds() const;

 private:
  std::string label_;
  double total_, every_;
  bool quiet_, tty_, finished_ = false;
  double last_report_ = -1.0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace foldkit
