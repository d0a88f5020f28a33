#include "relay/relay_link.hpp"

#include <algorithm>
#include <boost/asio/write.hpp>

namespace aquapool::relay {

namespace asio = boost::asio;

namespace {
constexpr std::size_t kMaxChunk = 64 * 1024;
constexpr std::size_t kMinChunk = 512;
constexpr int kMaxBackoffDoublings = 6;  // Linux caps its backoff too (at 120 s, far beyond any test)
}  // namespace

RelayLink::RelayLink(asio::ip::tcp::socket& from, asio::ip::tcp::socket& to, LinkEnvironment environment,
                     std::function<void()> on_failure, std::function<void()> on_finished)
    : from_(from),
      to_(to),
      env_(environment),
      on_failure_(std::move(on_failure)),
      on_finished_(std::move(on_finished)),
      timer_(from.get_executor()) {}

void RelayLink::pump(const std::shared_ptr<void>& keep_alive) {
  if (stopped_) return;
  read(keep_alive);
  write(keep_alive);
}

void RelayLink::stop() {
  stopped_ = true;
  timer_.cancel();
}

std::size_t RelayLink::read_size() const {
  // Under a throttle, small chunks keep the rate smooth (about 50 chunks a second).
  const auto bandwidth = env_.faults.bandwidth_bytes_per_s;
  if (bandwidth == 0) return kMaxChunk;
  return std::clamp<std::size_t>(bandwidth / 50, kMinChunk, kMaxChunk);
}

RelayLink::Clock::time_point RelayLink::due_time(std::size_t bytes) {
  const auto& faults = env_.faults;
  auto due = Clock::now() + faults.delay;
  if (faults.jitter.count() > 0) {
    std::uniform_int_distribution<std::int64_t> jitter(-faults.jitter.count(), faults.jitter.count());
    due += std::chrono::milliseconds(jitter(env_.random));
  }
  due = std::max(due, last_due_);  // a stream is delivered in order
  if (faults.bandwidth_bytes_per_s > 0) {
    // A chunk has arrived once its last byte crossed the link, which is busy with
    // the chunks before it.
    link_free_ = std::max(due, link_free_) +
                 std::chrono::nanoseconds(static_cast<std::int64_t>(bytes * 1'000'000'000ull / faults.bandwidth_bytes_per_s));
    due = link_free_;
  }
  last_due_ = due;
  return due;
}

void RelayLink::read(const std::shared_ptr<void>& keep_alive) {
  if (reading_ || source_ended_ || env_.faults.blackhole || held_bytes_ >= env_.max_held_bytes) return;
  reading_ = true;
  read_buffer_.resize(read_size());
  from_.async_read_some(asio::buffer(read_buffer_), [this, keep_alive](const boost::system::error_code& ec,
                                                                       std::size_t n) {
    reading_ = false;
    if (stopped_) return;
    if (ec == asio::error::eof) {
      source_ended_ = true;
    } else if (ec) {
      return on_failure_();
    } else {
      const auto due = due_time(n);
      held_.push_back({std::vector<std::byte>(read_buffer_.begin(), read_buffer_.begin() + static_cast<long>(n)), due});
      held_bytes_ += n;
    }
    pump(keep_alive);
  });
}

void RelayLink::write(const std::shared_ptr<void>& keep_alive) {
  if (writing_ || env_.faults.blackhole) return;
  if (held_.empty()) {
    if (source_ended_ && !finished_) {
      // Pass the half-close on, so the far side sees the end of the stream too.
      finished_ = true;
      boost::system::error_code ignored;
      to_.shutdown(asio::ip::tcp::socket::shutdown_send, ignored);
      on_finished_();
    }
    return;
  }
  const auto now = Clock::now();
  if (now < held_.front().due) return wait_until(held_.front().due, keep_alive);
  // Loss is drawn when a transmission is attempted, so it stops the moment the drop
  // condition ends; a lost attempt is retried after TCP's backed-off timeout.
  if (env_.faults.drop_probability > 0 && std::bernoulli_distribution(env_.faults.drop_probability)(env_.random)) {
    ++env_.chunks_lost;
    held_.front().due = now + env_.faults.retransmit_timeout * (1 << std::min(loss_streak_, kMaxBackoffDoublings));
    ++loss_streak_;
    return wait_until(held_.front().due, keep_alive);
  }
  loss_streak_ = 0;
  // Everything already due goes in one write, as TCP sends a window at once.
  out_.clear();
  std::size_t chunks = 0;
  while (chunks < held_.size() && held_[chunks].due <= now) {
    out_.insert(out_.end(), held_[chunks].bytes.begin(), held_[chunks].bytes.end());
    ++chunks;
  }
  writing_ = true;
  asio::async_write(to_, asio::buffer(out_),
                    [this, keep_alive, chunks](const boost::system::error_code& ec, std::size_t n) {
                      writing_ = false;
                      if (stopped_) return;
                      if (ec) return on_failure_();
                      env_.bytes_forwarded += n;
                      held_bytes_ -= n;
                      held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(chunks));
                      pump(keep_alive);
                    });
}

void RelayLink::wait_until(Clock::time_point due, const std::shared_ptr<void>& keep_alive) {
  if (timer_armed_) return;
  timer_armed_ = true;
  timer_.expires_at(due);
  timer_.async_wait([this, keep_alive](const boost::system::error_code& ec) {
    timer_armed_ = false;
    if (ec || stopped_) return;
    pump(keep_alive);
  });
}

}  // namespace aquapool::relay
