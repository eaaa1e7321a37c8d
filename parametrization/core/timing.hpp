/// \file timing.hpp
/// \brief Wall-clock timing of a stage: one steady-clock stopwatch for every layer.
#pragma once

#include <chrono>

namespace hf {

/// Wall time since t0 [s] (std::chrono::steady_clock).
inline double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Started when made; Seconds() is the wall time since then [s] (std::chrono::steady_clock,
/// monotonic, unaffected by changes of the system clock).
class StopWatch {
 public:
  StopWatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  void Restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hf
