// app/progress: the progress line of long runs. On a terminal it rewrites
// one line at most twice a second; into a log it prints a line only every
// 10 % of the run or every minute, so logs are not flooded.
#pragma once
#include <chrono>
#include <string>

namespace tumble::app {

class Progress {
 public:
  Progress(double total, std::string unit);
  // done: amount of work done (e.g. revolutions); rate_text: extra figures.
  void update(double done, const std::string& extra);
  void finish();

 private:
  double total_;
  std::string unit_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_;
  double last_fraction_ = -1.0;
  bool printed_ = false;
};

}  // namespace tumble::app
