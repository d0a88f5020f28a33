#include "node/checkpoint_keeper.hpp"

#include <algorithm>
#include <chrono>

#include <spdlog/spdlog.h>

#include "render/checkpoint.hpp"

namespace aquapool::node {

namespace {

using Clock = std::chrono::steady_clock;
using protocol::ErrorCode;
using protocol::ProtocolError;

// Pool elements of 4 KiB: a checkpoint is written as one range of whole elements.
constexpr std::uint32_t kElementSize = 4096;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::uint32_t elements_for(std::size_t bytes) {
  return static_cast<std::uint32_t>((bytes + kElementSize - 1) / kElementSize);
}

}  // namespace

std::string default_checkpoint_pool(const std::string& scene_name) { return "checkpoint." + scene_name; }

CheckpointKeeper::CheckpointKeeper(client::Client& client, CheckpointSettings settings, const render::World& world)
    : client_(client), settings_(std::move(settings)), stateful_(world.has_checkpoint_state()) {
  if (stateful_ && !settings_.pool.empty() && settings_.every > 0) writer_ = std::thread([this] { write_loop(); });
}

CheckpointKeeper::~CheckpointKeeper() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (writer_.joinable()) writer_.join();
}

std::optional<std::uint64_t> CheckpointKeeper::restore(render::World& world, std::uint64_t tick) {
  if (!stateful_ || settings_.pool.empty()) return std::nullopt;
  std::vector<std::byte> bytes;
  try {
    const auto handle = client_.attach(settings_.pool);
    client_.subscribe(handle);
    {
      auto reader = client_.reader(handle);
      const auto data = reader.acquire().data();
      bytes.assign(data.begin(), data.end());
    }
    client_.unsubscribe(handle);
  } catch (const ProtocolError& e) {
    if (e.code() == ErrorCode::UnknownPool) {
      spdlog::info("node: no checkpoint pool '{}' yet; replaying tick 0 to {}", settings_.pool, tick);
    } else {
      spdlog::warn("node: could not read checkpoint pool '{}' ({}); replaying tick 0 to {}", settings_.pool, e.what(), tick);
    }
    return std::nullopt;
  }
  const auto start = Clock::now();
  try {
    const render::Checkpoint found = render::decode_checkpoint(bytes);
    const std::uint64_t loaded = found.tick;
    if (loaded > tick) {
      spdlog::warn("node: the checkpoint in '{}' is of tick {}, past tick {} to draw (the tick went back); replaying from 0",
                   settings_.pool, loaded, tick);
      return std::nullopt;
    }
    world.restore_checkpoint(found);
    spdlog::info("node: loaded the checkpoint of tick {} from '{}' (a pool of {} bytes, {:.1f} ms); replaying ticks {} to {}",
                 loaded, settings_.pool, bytes.size(), ms_since(start), loaded, tick);
    return loaded;
  } catch (const render::CheckpointError& e) {
    if (e.field() == "empty") {
      spdlog::info("node: checkpoint pool '{}' holds none yet; replaying tick 0 to {}", settings_.pool, tick);
    } else {
      spdlog::warn("node: refused the checkpoint in '{}': {}; replaying tick 0 to {}", settings_.pool, e.what(), tick);
    }
    return std::nullopt;
  }
}

void CheckpointKeeper::after_step(const render::World& world) {
  if (!writer_.joinable()) return;
  const std::uint64_t tick = world.tick();
  if (last_saved_tick_ && tick / settings_.every == *last_saved_tick_ / settings_.every) return;
  last_saved_tick_ = tick;
  const auto start = Clock::now();
  auto bytes = world.save_checkpoint();
  const double save_ms = ms_since(start);
  {
    std::lock_guard lock(mutex_);
    save_ms_max_ = std::max(save_ms_max_, save_ms);
    pending_ = std::move(bytes);
    pending_tick_ = tick;
  }
  wake_.notify_all();
  spdlog::debug("node: checkpoint of tick {} serialised in {:.2f} ms on the frame loop", tick, save_ms);
}

void CheckpointKeeper::write_loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
    if (!pending_) return;  // stopping, nothing left to send
    const auto bytes = std::move(*pending_);
    const std::uint64_t tick = pending_tick_;
    pending_.reset();
    lock.unlock();
    send(bytes, tick);
    lock.lock();
  }
}

void CheckpointKeeper::send(const std::vector<std::byte>& bytes, std::uint64_t tick) {
  const auto start = Clock::now();
  const auto skip = [&](const std::string& why) {
    spdlog::warn("node: checkpoint of tick {} not written to '{}': {}", tick, settings_.pool, why);
  };
  try {
    if (!handle_) {
      try {
        handle_ = client_.attach(settings_.pool);
      } catch (const ProtocolError& e) {
        if (e.code() != ErrorCode::UnknownPool) throw;
        // A quarter more than the first checkpoint: the flakes in the air vary a little.
        const std::uint32_t count = elements_for(bytes.size() + bytes.size() / 4);
        handle_ = client_.allocate(settings_.pool, protocol::PoolKind::Data, count, kElementSize);
      }
    }
    const std::size_t capacity = static_cast<std::size_t>(handle_->element_count()) * handle_->element_size();
    if (bytes.size() > capacity) {
      skip(std::to_string(bytes.size()) + " bytes do not fit the pool's " + std::to_string(capacity));
      return;
    }
    const std::uint32_t count = elements_for(bytes.size());
    protocol::ElementRange range{.first = 0, .count = count, .bytes = {}};
    range.bytes.assign(bytes.begin(), bytes.end());
    range.bytes.resize(static_cast<std::size_t>(count) * handle_->element_size());
    client_.write(*handle_, {std::move(range)});
  } catch (const std::exception& e) {  // the server's refusal, a timeout, a lost connection
    skip(e.what());
    return;
  }
  const double send_ms = ms_since(start);
  std::lock_guard lock(mutex_);
  spdlog::info("node: checkpoint of tick {} written to '{}' ({} bytes, sent in {:.1f} ms beside the frame loop; "
               "serialising took at most {:.2f} ms on it)",
               tick, settings_.pool, bytes.size(), send_ms, save_ms_max_);
}

}  // namespace aquapool::node
