// timer.h: the one wall clock of the suite (std::chrono::steady_clock, monotonic). Durations
// measured with it go into reports as timing lines only: no result depends on them.
#pragma once

#include <chrono>

namespace paa {

// [s] since an arbitrary fixed origin (only differences mean anything).
inline double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The wall time since construction (or the last restart).
class Stopwatch {
 public:
  Stopwatch() : start_(now_seconds()) {}
  void restart() { start_ = now_seconds(); }
  double seconds() const { return now_seconds() - start_; }  // [s]

 private:
  double start_;
};

}  // namespace paa
