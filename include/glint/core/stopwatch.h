// glint/core/stopwatch.h -- wall-clock time of a stage, for reports and the benchmarks (`glint
// bench`, a port's `bench`), and the median they report.
//
// Conventions
//  - std::chrono::steady_clock (monotonic: never goes back when the system clock is set).
//  - Milliseconds or seconds as double. Timings only ever go to reports; no result depends
//    on them (determinism).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace glint {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  Stopwatch() : start_(Clock::now()) {}
  // Starts again from now.
  void restart() { start_ = Clock::now(); }
  // Time since construction or the last restart().
  double ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_;
};

// Milliseconds from t0 to now, for code that keeps time points of its own.
inline double ms_since(Stopwatch::Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Stopwatch::Clock::now() - t0).count();
}

// The median of a run's timings: the middle one, or the mean of the middle two; 0 for none.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace glint
