#include "bench/compare/baselines/zmq_link.hpp"

#include <cerrno>
#include <stdexcept>

#include <zmq.h>

namespace aquapool::bench::compare::baselines {
namespace {

std::runtime_error zmq_failure(const std::string& what) {
  return std::runtime_error("zeromq " + what + ": " + zmq_strerror(zmq_errno()));
}

// A context and one socket, closed without lingering: the bench never waits for
// unsent messages at exit.
class Socket {
 public:
  explicit Socket(int type) : context_(zmq_ctx_new()) {
    if (context_ == nullptr) throw zmq_failure("context");
    socket_ = zmq_socket(context_, type);
    if (socket_ == nullptr) {
      zmq_ctx_term(context_);
      throw zmq_failure("socket");
    }
    const int linger = 0;
    zmq_setsockopt(socket_, ZMQ_LINGER, &linger, sizeof(linger));
  }
  ~Socket() {
    zmq_close(socket_);
    zmq_ctx_term(context_);
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  void* get() const { return socket_; }

 private:
  void* context_;
  void* socket_ = nullptr;
};

class ZmqPublishingSide : public PublishingSide {
 public:
  ZmqPublishingSide() : socket_(ZMQ_PUB) {
    if (zmq_bind(socket_.get(), "tcp://127.0.0.1:*") != 0) throw zmq_failure("bind tcp://127.0.0.1:*");
    char endpoint[256] = {};
    std::size_t size = sizeof(endpoint);
    if (zmq_getsockopt(socket_.get(), ZMQ_LAST_ENDPOINT, endpoint, &size) != 0) throw zmq_failure("last endpoint");
    address_ = endpoint;
  }

  std::string address() const override { return address_; }

  void publish(std::span<const std::byte> payload) override {
    if (zmq_send(socket_.get(), payload.data(), payload.size(), 0) < 0) throw zmq_failure("send");
  }

 private:
  Socket socket_;
  std::string address_;
};

class ZmqReceivingSide : public ReceivingSide {
 public:
  ZmqReceivingSide(const std::string& address, PayloadHandler handler)
      : socket_(ZMQ_SUB), handler_(std::move(handler)) {
    if (address.rfind("tcp://127.0.0.1:", 0) != 0) {
      throw std::runtime_error("zeromq address '" + address + "': expected tcp://127.0.0.1:PORT (loopback only)");
    }
    if (zmq_setsockopt(socket_.get(), ZMQ_SUBSCRIBE, "", 0) != 0) throw zmq_failure("subscribe");
    if (zmq_connect(socket_.get(), address.c_str()) != 0) throw zmq_failure("connect " + address);
  }

  void poll(std::chrono::milliseconds timeout) override {
    zmq_pollitem_t item{socket_.get(), 0, static_cast<short>(ZMQ_POLLIN), 0};
    if (zmq_poll(&item, 1, static_cast<long>(timeout.count())) <= 0) return;
    for (;;) {
      zmq_msg_t message;
      zmq_msg_init(&message);
      if (zmq_msg_recv(&message, socket_.get(), ZMQ_DONTWAIT) < 0) {
        zmq_msg_close(&message);
        if (zmq_errno() == EAGAIN) return;
        throw zmq_failure("receive");
      }
      handler_(std::span(static_cast<const std::byte*>(zmq_msg_data(&message)), zmq_msg_size(&message)));
      zmq_msg_close(&message);
    }
  }

 private:
  Socket socket_;
  PayloadHandler handler_;
};

}  // namespace

std::unique_ptr<PublishingSide> start_zmq_side(const LinkOptions&) { return std::make_unique<ZmqPublishingSide>(); }

std::unique_ptr<ReceivingSide> connect_zmq_receiver(const LinkOptions&, const std::string& address,
                                                    PayloadHandler handler) {
  return std::make_unique<ZmqReceivingSide>(address, std::move(handler));
}

}  // namespace aquapool::bench::compare::baselines
