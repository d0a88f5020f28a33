#include "bench/faults/fault_run.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "bench/harness/stop_on_exit.hpp"
#include "bench/harness/tcp_client_options.hpp"
#include "client/client.hpp"
#include "relay/fault_script.hpp"

namespace aquapool::bench::faults {

using harness::StopOnExit;
using harness::tcp_client_options;

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kFloatsPerElement = 4;
constexpr std::uint32_t kElementBytes = kFloatsPerElement * 4;

client::ClientOptions options_for(const FaultRunOptions& run, std::uint16_t port, const std::string& name,
                                  const std::string& role) {
  auto o = tcp_client_options(port, name, role, std::chrono::milliseconds(1000));
  o.token = run.token;
  return o;
}

// What one subscriber saw, in arrival order (filled on its event thread).
struct VersionLog {
  std::mutex mutex;
  std::vector<std::pair<Clock::time_point, std::uint64_t>> seen;
  std::uint64_t went_back = 0;

  void add(std::uint64_t version) {
    std::lock_guard lock(mutex);
    if (!seen.empty() && version < seen.back().second) ++went_back;
    seen.emplace_back(Clock::now(), version);
  }
  std::uint64_t latest() {
    std::lock_guard lock(mutex);
    return seen.empty() ? 0 : seen.back().second;
  }
  // Milliseconds from `since` until the first version ≥ `target` (0 if held before).
  double time_to(std::uint64_t target, Clock::time_point since) {
    std::lock_guard lock(mutex);
    for (const auto& [when, version] : seen) {
      if (version >= target) return std::max(0.0, std::chrono::duration<double, std::milli>(when - since).count());
    }
    return -1;
  }
};

std::vector<std::byte> element_of(std::uint64_t k) {
  std::vector<std::byte> bytes(kElementBytes);
  const auto value = static_cast<float>(k);  // exact below 2²⁴ writes
  for (std::uint32_t i = 0; i < kFloatsPerElement; ++i) std::memcpy(bytes.data() + i * sizeof(float), &value, sizeof value);
  return bytes;
}

float first_float(const pools::Pool& pool, std::uint32_t index) {
  float value = 0;
  std::memcpy(&value, pool.element(index).data(), sizeof value);
  return value;
}

bool wait_for(const std::function<bool()>& done, std::chrono::milliseconds limit) {
  const auto deadline = Clock::now() + limit;
  while (!done()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

std::vector<FaultScenario> standard_fault_scenarios() {
  return {
      {"blackhole 1 s", "0 blackhole on\n1000 blackhole off\n"},
      {"delay 75±50 ms for 2 s", "0 delay 75 50\n2000 clear\n"},
      {"drop 50 % for 1 s", "0 drop 0.5\n1000 clear\n"},
      {"cut", "0 cut\n"},
  };
}

double FaultRunResult::max_recovery_ms() const {
  double worst = 0;
  for (const double r : recovery_ms) {
    if (r < 0) return -1;
    worst = std::max(worst, r);
  }
  return worst;
}

FaultRunResult run_fault_scenario(const FaultRunOptions& options, const FaultScenario& scenario) {
  const auto script = relay::parse_fault_script(scenario.script, scenario.name);
  const auto fault_length = script.steps.back().at;
  relay::Relay relay({.target_host = options.server_host, .target_port = options.server_port, .seed = options.seed});

  std::atomic<std::uint64_t> reconnects{0};
  const auto count_reconnects = [&reconnects](const client::ConnectionEvent& event) {
    if (event.state == client::ConnectionState::Connected && event.reconnected) ++reconnects;
  };

  auto observer_options = options_for(options, options.server_port, "fault-observer", "writer");
  observer_options.host = options.server_host;
  client::Client observer(observer_options);
  const auto pool = observer.allocate(options.pool, protocol::PoolKind::Data, options.elements, kElementBytes);
  observer.subscribe(pool);
  auto observer_view = observer.reader(pool);

  // Logs first: a subscriber's callback may still run while it is destroyed.
  std::vector<std::unique_ptr<VersionLog>> logs;
  std::vector<std::unique_ptr<client::Client>> subscribers;
  for (std::size_t i = 0; i < options.subscribers; ++i) {
    auto o = options_for(options, relay.port(), "fault-subscriber-" + std::to_string(i), "node");
    o.on_connection = count_reconnects;
    subscribers.push_back(std::make_unique<client::Client>(o));
    auto& log = *logs.emplace_back(std::make_unique<VersionLog>());
    const auto handle = subscribers.back()->attach(options.pool);
    subscribers.back()->subscribe(handle, [&log](const pools::Pool& state, const protocol::Update&) {
      log.add(state.version());
    });
  }

  auto writer_options = options_for(options, relay.port(), "fault-writer", "writer");
  writer_options.on_connection = count_reconnects;
  client::Client writer(writer_options);
  const auto writer_pool = writer.attach(options.pool);
  std::vector<std::uint64_t> acked(options.elements, 0);  // largest acknowledged k per element
  std::atomic<bool> writing{true};
  FaultRunResult result;
  result.scenario = scenario.name;
  std::thread writer_thread([&] {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.write_hz));
    auto next = Clock::now();
    for (std::uint64_t k = 1; writing; ++k) {
      const auto index = static_cast<std::uint32_t>(k % options.elements);
      try {
        writer.write_element(writer_pool, index, element_of(k));
        acked[index] = k;
        ++result.acked_writes;
      } catch (const protocol::ProtocolError&) {
        ++result.failed_writes;
      }
      next += period;
      std::this_thread::sleep_until(std::max(next, Clock::now() - period));
    }
  });
  StopOnExit stop_writer{writing, writer_thread};

  std::this_thread::sleep_for(options.settle);
  relay.run_script(script);
  const auto fault_end = Clock::now() + fault_length;
  std::this_thread::sleep_until(fault_end);
  // The server's own version when the fault ended: asked directly, past the relay.
  result.version_at_fault_end = observer.attach(options.pool).info_at_attach().version;
  wait_for([&] {
    return std::all_of(logs.begin(), logs.end(), [&](auto& log) { return log->latest() >= result.version_at_fault_end; });
  }, options.give_up);
  for (auto& log : logs) result.recovery_ms.push_back(log->time_to(result.version_at_fault_end, fault_end));

  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // clean running after recovery
  writing = false;
  writer_thread.join();
  result.final_version = observer.attach(options.pool).info_at_attach().version;
  const auto all_final = [&] {
    if (observer_view.acquire().version() != result.final_version) return false;
    return std::all_of(logs.begin(), logs.end(), [&](auto& log) { return log->latest() == result.final_version; });
  };
  wait_for(all_final, options.give_up);

  const pools::Pool& truth = observer_view.acquire();
  for (std::uint32_t i = 0; i < options.elements; ++i) {
    if (acked[i] != 0 && first_float(truth, i) < static_cast<float>(acked[i])) ++result.lost_acked_writes;
  }
  result.converged = truth.version() == result.final_version;
  for (auto& subscriber : subscribers) {
    auto view = subscriber->reader(subscriber->attach(options.pool));
    const pools::Pool& replica = view.acquire();
    const bool same = replica.version() == truth.version() && std::ranges::equal(replica.data(), truth.data());
    result.converged = result.converged && same;
  }
  for (auto& log : logs) result.versions_went_back += log->went_back;
  result.reconnects = reconnects;
  result.relay = relay.stats();
  return result;
}

}  // namespace aquapool::bench::faults
