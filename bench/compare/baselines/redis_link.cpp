#include "bench/compare/baselines/redis_link.hpp"

#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include <hiredis/hiredis.h>
#include <poll.h>

#include "bench/compare/baselines/free_port.hpp"
#include "bench/harness/child_process.hpp"

namespace aquapool::bench::compare::baselines {

using harness::ChildProcess;
using harness::ChildSpec;

namespace {

constexpr const char* kChannel = "aquapool-compare";
constexpr int kStartAttempts = 3;  // a fresh port each time another process took ours

using Context = std::unique_ptr<redisContext, decltype(&redisFree)>;
using Reply = std::unique_ptr<redisReply, decltype(&freeReplyObject)>;

Reply command_reply(void* raw) { return Reply(static_cast<redisReply*>(raw), &freeReplyObject); }

timeval to_timeval(std::chrono::milliseconds ms) {
  return timeval{static_cast<time_t>(ms.count() / 1000), static_cast<suseconds_t>((ms.count() % 1000) * 1000)};
}

// A connection, or the reason there is none.
Context connect_to(std::uint16_t port, std::chrono::milliseconds timeout, std::string& error) {
  Context context(redisConnectWithTimeout("127.0.0.1", port, to_timeval(timeout)), &redisFree);
  if (!context) {
    error = "cannot allocate a hiredis context";
  } else if (context->err != 0) {
    error = context->errstr;
    context.reset();
  }
  return context;
}

std::uint16_t parse_port(const std::string& address) {
  try {
    std::size_t used = 0;
    const auto port = std::stoul(address, &used);
    if (used == address.size() && port > 0 && port < 65536) return static_cast<std::uint16_t>(port);
  } catch (const std::exception&) {
  }
  throw std::runtime_error("redis address '" + address + "': expected a port number");
}

class RedisServer {
 public:
  explicit RedisServer(const LinkOptions& options) {
    for (int attempt = 0; attempt < kStartAttempts; ++attempt) {
      port_ = free_loopback_port();
      ChildSpec spec;
      spec.program = "redis-server";
      // Its own instance: loopback, no RDB snapshots, no AOF, nothing written to disk.
      spec.args = {"--bind", "127.0.0.1", "--port", std::to_string(port_), "--save", "", "--appendonly", "no",
                   "--protected-mode", "yes", "--daemonize", "no", "--dir", options.work_dir};
      spec.log_file = options.work_dir + "/redis-server.log";
      process_.emplace(spec);
      if (answers_ping(options.timeout)) return;
      process_->stop();
      process_.reset();
    }
    throw std::runtime_error("redis-server did not answer PING on 127.0.0.1 in " + std::to_string(kStartAttempts) +
                             " attempts (see " + options.work_dir + "/redis-server.log)");
  }

  std::uint16_t port() const { return port_; }
  int pid() const { return process_->pid(); }

 private:
  std::uint16_t port_ = 0;
  std::optional<ChildProcess> process_;

  bool answers_ping(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline && process_->running()) {
      std::string error;
      if (auto context = connect_to(port_, std::chrono::milliseconds(200), error)) {
        const auto reply = command_reply(redisCommand(context.get(), "PING"));
        if (reply && reply->type == REDIS_REPLY_STATUS) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
};

class RedisPublishingSide : public PublishingSide {
 public:
  explicit RedisPublishingSide(const LinkOptions& options) : server_(options), context_(nullptr, &redisFree) {
    std::string error;
    context_ = connect_to(server_.port(), options.timeout, error);
    if (!context_) throw std::runtime_error("redis publisher: " + error);
  }

  std::string address() const override { return std::to_string(server_.port()); }
  std::optional<int> server_pid() const override { return server_.pid(); }

  void publish(std::span<const std::byte> payload) override {
    const auto reply = command_reply(redisCommand(context_.get(), "PUBLISH %s %b", kChannel, payload.data(), payload.size()));
    if (!reply) throw std::runtime_error(std::string("redis PUBLISH: ") + context_->errstr);
    if (reply->type != REDIS_REPLY_INTEGER) throw std::runtime_error("redis PUBLISH: unexpected reply type " + std::to_string(reply->type));
  }

 private:
  RedisServer server_;
  Context context_;
};

class RedisReceivingSide : public ReceivingSide {
 public:
  RedisReceivingSide(const LinkOptions& options, const std::string& address, PayloadHandler handler)
      : context_(nullptr, &redisFree), handler_(std::move(handler)) {
    const auto port = parse_port(address);
    std::string error;
    context_ = connect_to(port, options.timeout, error);
    if (!context_) throw std::runtime_error("redis subscriber to 127.0.0.1:" + address + ": " + error);
    const auto reply = command_reply(redisCommand(context_.get(), "SUBSCRIBE %s", kChannel));
    if (!reply || reply->type != REDIS_REPLY_ARRAY) {
      throw std::runtime_error("redis SUBSCRIBE on 127.0.0.1:" + address + " was not confirmed");
    }
  }

  void poll(std::chrono::milliseconds timeout) override {
    if (take_buffered()) return;
    pollfd ready{context_->fd, POLLIN, 0};
    if (::poll(&ready, 1, static_cast<int>(timeout.count())) <= 0) return;
    if (redisBufferRead(context_.get()) != REDIS_OK) {
      throw std::runtime_error(std::string("redis subscriber: ") + context_->errstr);
    }
    take_buffered();
  }

 private:
  Context context_;
  PayloadHandler handler_;

  // Hands over every whole reply already read; true when there was one.
  bool take_buffered() {
    bool any = false;
    for (;;) {
      void* raw = nullptr;
      if (redisGetReplyFromReader(context_.get(), &raw) != REDIS_OK) {
        throw std::runtime_error(std::string("redis subscriber: ") + context_->errstr);
      }
      if (raw == nullptr) return any;
      const auto reply = command_reply(raw);
      any = true;
      // A pushed message is ["message", channel, payload]; anything else is not ours.
      if (reply->type != REDIS_REPLY_ARRAY || reply->elements != 3) continue;
      const auto* kind = reply->element[0];
      const auto* body = reply->element[2];
      if (kind->type != REDIS_REPLY_STRING || std::string(kind->str, kind->len) != "message" ||
          body->type != REDIS_REPLY_STRING) {
        continue;
      }
      handler_(std::span(reinterpret_cast<const std::byte*>(body->str), body->len));
    }
  }
};

}  // namespace

std::optional<std::string> redis_unavailable() {
  if (std::system("command -v redis-server >/dev/null 2>&1") != 0) return "redis-server is not installed";
  return std::nullopt;
}

std::unique_ptr<PublishingSide> start_redis_side(const LinkOptions& options) {
  return std::make_unique<RedisPublishingSide>(options);
}

std::unique_ptr<ReceivingSide> connect_redis_receiver(const LinkOptions& options, const std::string& address,
                                                      PayloadHandler handler) {
  return std::make_unique<RedisReceivingSide>(options, address, std::move(handler));
}

}  // namespace aquapool::bench::compare::baselines
