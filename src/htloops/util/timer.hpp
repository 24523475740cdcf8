// Wall-clock time of the library's stages: the reports' "timings", progress lines, time limits.
#pragma once

#include <chrono>

namespace htloops {

using Clock = std::chrono::steady_clock;

// Seconds from t until now.
inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace htloops
