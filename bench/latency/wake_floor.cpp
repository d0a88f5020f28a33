#include "bench/latency/wake_floor.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include <pthread.h>
#include <sched.h>
#include <sys/eventfd.h>
#include <unistd.h>

namespace aquapool::bench::latency {
namespace {

using Clock = std::chrono::steady_clock;

// How long the waker keeps its CPU after a write: about one more send of a fan-out.
constexpr auto kWakerBusy = std::chrono::microseconds(30);

bool pin(pthread_t thread, std::size_t cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(thread, sizeof set, &set) == 0;
}

// The CPUs this process may run on.
std::vector<std::size_t> allowed_cpus() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  std::vector<std::size_t> cpus;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return cpus;
  for (std::size_t cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &allowed)) cpus.push_back(cpu);
  }
  return cpus;
}

class EventFd {
 public:
  EventFd() : fd_(eventfd(0, EFD_CLOEXEC)) {}
  ~EventFd() {
    if (fd_ >= 0) close(fd_);
  }
  EventFd(const EventFd&) = delete;
  EventFd& operator=(const EventFd&) = delete;
  bool valid() const { return fd_ >= 0; }
  bool signal() const {
    const std::uint64_t one = 1;
    return write(fd_, &one, sizeof one) == sizeof one;
  }
  bool wait() const {
    std::uint64_t count = 0;
    return read(fd_, &count, sizeof count) == sizeof count;
  }

 private:
  int fd_;
};

}  // namespace

std::optional<std::vector<double>> wake_latency_us(WakeCpu where, std::size_t rounds, double rate_hz) {
  const auto cpus = allowed_cpus();
  if (cpus.size() < (where == WakeCpu::Same ? 1u : 2u)) return std::nullopt;
  const std::size_t waker_cpu = cpus[0];
  const std::size_t wakee_cpu = where == WakeCpu::Same ? cpus[0] : cpus[1];
  EventFd wake;
  EventFd done;
  if (!wake.valid() || !done.valid()) return std::nullopt;

  // The process's own mask comes back once the run is over.
  cpu_set_t mask_before;
  const bool had_mask = pthread_getaffinity_np(pthread_self(), sizeof mask_before, &mask_before) == 0;
  if (!had_mask || !pin(pthread_self(), waker_cpu)) return std::nullopt;

  std::atomic<Clock::rep> sent_at{0};
  std::atomic<bool> pinned{false};
  std::atomic<bool> stop{false};
  std::vector<double> latency;
  latency.reserve(rounds);
  std::thread wakee([&] {
    pinned = pin(pthread_self(), wakee_cpu);
    done.signal();
    while (wake.wait() && !stop) {
      latency.push_back(std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch() -
                                                                  Clock::duration(sent_at.load()))
                            .count());
      done.signal();
    }
  });
  done.wait();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  auto next = Clock::now();
  for (std::size_t i = 0; pinned && i < rounds; ++i) {
    std::this_thread::sleep_until(next);
    next += period;
    sent_at = Clock::now().time_since_epoch().count();
    if (!wake.signal()) break;
    const auto busy_until = Clock::now() + kWakerBusy;
    while (Clock::now() < busy_until) {
    }
    done.wait();
  }
  stop = true;
  wake.signal();
  wakee.join();
  pthread_setaffinity_np(pthread_self(), sizeof mask_before, &mask_before);
  if (!pinned) return std::nullopt;
  return latency;
}

}  // namespace aquapool::bench::latency
