#pragma once
// One direction of one relayed connection: reads chunks from one socket, gives each
// a due time from the current FaultState, and writes them to the other socket in
// order once due. Internal to relay.cpp; runs on the relay's I/O thread only.

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstddef>
#include <deque>
#include <functional>
#include <random>
#include <vector>

#include "relay/fault_state.hpp"

namespace aquapool::relay {

struct LinkEnvironment {
  const FaultState& faults;
  std::mt19937_64& random;
  std::size_t max_held_bytes;
  std::uint64_t& bytes_forwarded;
  std::uint64_t& chunks_lost;
};

class RelayLink {
 public:
  using Clock = std::chrono::steady_clock;

  RelayLink(boost::asio::ip::tcp::socket& from, boost::asio::ip::tcp::socket& to, LinkEnvironment environment,
            std::function<void()> on_failure, std::function<void()> on_finished);

  // Starts (or resumes, after a blackhole or when held bytes drained) reading and
  // writing as far as the current faults allow. `keep_alive` is captured by the
  // pending operations so that the connection outlives them.
  void pump(const std::shared_ptr<void>& keep_alive);
  void stop();
  bool finished() const { return finished_; }  // the source ended and all was written

 private:
  struct Chunk {
    std::vector<std::byte> bytes;
    Clock::time_point due;
  };

  void read(const std::shared_ptr<void>& keep_alive);
  void write(const std::shared_ptr<void>& keep_alive);
  void wait_until(Clock::time_point due, const std::shared_ptr<void>& keep_alive);
  Clock::time_point due_time(std::size_t bytes);
  std::size_t read_size() const;

  boost::asio::ip::tcp::socket& from_;
  boost::asio::ip::tcp::socket& to_;
  LinkEnvironment env_;
  std::function<void()> on_failure_;
  std::function<void()> on_finished_;
  boost::asio::steady_timer timer_;
  std::deque<Chunk> held_;
  std::size_t held_bytes_ = 0;
  std::vector<std::byte> read_buffer_;
  std::vector<std::byte> out_;  // the write in flight
  int loss_streak_ = 0;         // consecutive lost attempts of the head chunk
  Clock::time_point last_due_{};
  Clock::time_point link_free_{};
  bool reading_ = false, writing_ = false, timer_armed_ = false;
  bool source_ended_ = false, finished_ = false, stopped_ = false;
};

}  // namespace aquapool::relay
