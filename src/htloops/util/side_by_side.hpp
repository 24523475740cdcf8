// Two tasks at once: one on the calling thread, one on a second thread.
#pragma once

#include <exception>
#include <thread>

namespace htloops {

// Runs `here` on the calling thread while `there` runs on a second thread, and returns
// when both have ended. An exception from either is rethrown after both have ended
// (`here`'s if both threw).
template <class Here, class There>
void run_side_by_side(Here&& here, There&& there) {
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      there();
    } catch (...) {
      error = std::current_exception();
    }
  });
  try {
    here();
  } catch (...) {
    worker.join();
    throw;
  }
  worker.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace htloops
