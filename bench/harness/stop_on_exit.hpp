#pragma once
// Clears a thread's run flag and joins it however the scope ends, so that an
// exception in the measuring thread never leaves a joinable std::thread behind
// (which would terminate the bench).

#include <atomic>
#include <thread>

namespace aquapool::bench::harness {

struct StopOnExit {
  std::atomic<bool>& running;
  std::thread& thread;
  ~StopOnExit() {
    running = false;
    if (thread.joinable()) thread.join();
  }
};

}  // namespace aquapool::bench::harness
