// Two threads for one piece of work (internal): the likelihood's pair loops and the batch
// prediction each split their work in two halves, the second on a thread of its own.
//
//   run_on_two_threads([&] { body(0, split); }, [&] { body(split, n); });
#pragma once

#include <exception>
#include <thread>

namespace pantopt::surrogate::kriging {

// Runs `there` on a second thread and `here` on this one and waits for both. An exception of
// either is rethrown once both have ended (this thread's first), so that neither is left running
// on the caller's data.
template <class Here, class There>
void run_on_two_threads(const Here& here, const There& there) {
  std::exception_ptr error;
  std::thread other([&] {
    try {
      there();
    } catch (...) {
      error = std::current_exception();
    }
  });
  try {
    here();
  } catch (...) {
    other.join();
    throw;
  }
  other.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace pantopt::surrogate::kriging
