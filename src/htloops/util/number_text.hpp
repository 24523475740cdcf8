// A number as a message shows a limit or a value the caller gave: %g ("30", "0.5", "1e+06").
#pragma once

#include <cstdio>
#include <string>

namespace htloops {

inline std::string short_number_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", x);
  return buffer;
}

}  // namespace htloops
