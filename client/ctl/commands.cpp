#include "client/ctl/commands.hpp"

#include <fmt/format.h>

#include <condition_variable>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <ostream>

#include "pools/element_json.hpp"

namespace aquapool::client::ctl {

using nlohmann::json;

namespace {

json elements_json(const pools::Pool& pool, std::uint32_t first, std::uint32_t count) {
  json values = json::array();
  for (std::uint32_t i = first; i < first + count; ++i) {
    values.push_back(pools::element_to_json(pool.info().kind, pool.element(i)));
  }
  return values;
}

}  // namespace

void list_pools(Client& client, std::ostream& out) {
  out << std::left << std::setw(32) << "NAME" << std::setw(11) << "KIND" << std::setw(9) << "SIZE" << std::setw(9)
      << "COUNT"
      << "VERSION\n";
  for (const auto& pool : client.list_pools()) {
    out << std::setw(32) << pool.name << std::setw(11) << pools::kind_name(pool.kind) << std::setw(9)
        << pool.element_size << std::setw(9) << pool.element_count << pool.version << '\n';
  }
}

void print_stats(Client& client, std::ostream& out) {
  // {} prints the shortest exact form: 1234567, not 1.23457e+06.
  for (const auto& entry : client.stats()) out << fmt::format("{} {}\n", entry.name, entry.value);
}

void dump_pool(Client& client, const std::string& pool, std::ostream& out) {
  const auto handle = client.attach(pool);
  client.subscribe(handle);
  auto reader = client.reader(handle);
  const auto& state = reader.acquire();
  const json dump = {{"pool", state.info().name},
                     {"kind", pools::kind_name(state.info().kind)},
                     {"version", state.version()},
                     {"commit_time_ns", state.commit_time_ns()},
                     {"present_at_ns", state.present_at_ns()},
                     {"elements", elements_json(state, 0, state.element_count())}};
  out << dump.dump(2) << '\n';
}

void write_element(Client& client, const std::string& pool, std::uint32_t index, const std::string& text,
                   std::ostream& out) {
  json fields;
  try {
    fields = json::parse(text);
  } catch (const json::parse_error& e) {
    throw protocol::ProtocolError(protocol::ErrorCode::InvalidArgument, "element JSON: " + std::string(e.what()));
  }
  const auto handle = client.attach(pool);
  // The fields given replace those of the current value, so read it first.
  client.subscribe(handle);
  auto reader = client.reader(handle);
  const auto& current = reader.acquire();
  const auto bytes = pools::element_from_json(handle.kind(), fields, current.element(index));
  const auto ack = client.write_element(handle, index, bytes);
  out << "version " << ack.version << '\n';
}

void watch_pool(Client& client, const std::string& pool, const WatchLimits& limits, std::ostream& out) {
  // Shared with the callback, which may outlive this call if unsubscribing fails.
  struct Progress {
    std::mutex mutex;
    std::condition_variable done;
    std::uint64_t printed = 0;
  };
  auto progress = std::make_shared<Progress>();
  const auto handle = client.attach(pool);
  client.subscribe(handle, [progress, &client, &out](const pools::Pool& state, const protocol::Update& update) {
    const double latency_ms = static_cast<double>(client.server_now_ns() - update.commit_time_ns) / 1e6;
    json ranges = json::array();
    for (const auto& range : update.ranges) {
      ranges.push_back({{"first", range.first},
                        {"count", range.count},
                        {"values", elements_json(state, range.first, range.count)}});
    }
    const bool snapshot = update.commits == 0;
    const json line = {{snapshot ? "snapshot" : "version", update.version},
                       {"commits", update.commits},
                       {"latency_ms", latency_ms},
                       {"ranges", ranges}};
    std::lock_guard lock(progress->mutex);
    out << line.dump() << std::endl;
    if (!snapshot) ++progress->printed;
    progress->done.notify_all();
  });
  std::unique_lock lock(progress->mutex);
  const auto enough = [&] { return limits.count && progress->printed >= *limits.count; };
  if (limits.seconds) {
    progress->done.wait_for(lock, std::chrono::duration<double>(*limits.seconds), enough);
  } else {
    progress->done.wait(lock, enough);
  }
  lock.unlock();
  client.unsubscribe(handle);
}

}  // namespace aquapool::client::ctl
