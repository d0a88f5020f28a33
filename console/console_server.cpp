#include "console/console_server.hpp"

#include <charconv>
#include <chrono>
#include <deque>
#include <optional>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "console/http_routes.hpp"
#include "console/websocket_push.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::console {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

constexpr std::chrono::milliseconds kTick{100};  // 10 Hz: the page's newest thumbnails
constexpr std::chrono::seconds kRequestTime{10};
constexpr std::size_t kRequestLimit = 64 * 1024;
constexpr std::uint32_t kDefaultWidth = 320;
constexpr std::chrono::seconds kPageSilence{20};  // a ping after half of it

std::uint32_t width_from(std::string_view text) {
  std::uint32_t width = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), width);
  return ec == std::errc() && end == text.data() + text.size() && width > 0 ? width : kDefaultWidth;
}

PushClock push_clock() {
  const auto wall = std::chrono::system_clock::now().time_since_epoch();
  return {protocol::steady_now_ns(), std::chrono::duration<double, std::milli>(wall).count()};
}

// Why a connection ended, once, at debug: a browser closing a tab is no event.
void ended(const beast::error_code& ec, const char* what) {
  if (ec == websocket::error::closed || ec == http::error::end_of_stream || ec == net::error::operation_aborted) return;
  spdlog::debug("console: connection ended in {}: {}", what, ec.message());
}

struct Shared;

// Counts a connection against kMaxConnections for as long as it lives.
class ConnectionSlot {
 public:
  explicit ConnectionSlot(std::size_t& count) : count_(&count) { ++*count_; }
  ConnectionSlot(ConnectionSlot&& other) noexcept : count_(std::exchange(other.count_, nullptr)) {}
  ConnectionSlot& operator=(ConnectionSlot&&) = delete;
  ~ConnectionSlot() {
    if (count_) --*count_;
  }

 private:
  std::size_t* count_;
};

class PageSocket;

struct Shared {
  RoomSampler& sampler;
  LoginGate gate;
  std::size_t connections = 0;
  std::uint64_t refused = 0;
  std::vector<std::weak_ptr<PageSocket>> pages{};
};

class PageSocket : public std::enable_shared_from_this<PageSocket> {
 public:
  PageSocket(tcp::socket socket, Shared& shared, ConnectionSlot slot, std::uint32_t width)
      : ws_(std::move(socket)), shared_(shared), slot_(std::move(slot)), plan_(width) {}

  void start(http::request<http::string_body> request) {
    // Beast's server defaults drop a page that sends nothing for 5 minutes, and a page
    // only sends when resized; pings make a live page answer, and a gone one go.
    auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
    timeouts.idle_timeout = kPageSilence;
    timeouts.keep_alive_pings = true;
    ws_.set_option(timeouts);
    ws_.read_message_max(4096);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return ended(ec, "websocket accept");
      self->shared_.pages.push_back(self);
      self->read();
    });
  }

  // One tick's push: the room message and the thumbnails this page has not seen.
  void push(const PushClock& clock) {
    if (!outbox_.empty()) return;  // still writing the last tick's: skip this one
    const std::string room = room_message(shared_.sampler);
    outbox_.push_back({true, std::vector<std::uint8_t>(room.begin(), room.end())});
    for (const std::size_t i : plan_.due(shared_.sampler)) {
      const auto jpeg = shared_.sampler.thumbnail(i, plan_.width());
      if (!jpeg) continue;
      const auto& view = shared_.sampler.views()[i];
      outbox_.push_back({false, thumbnail_message(view, *jpeg, clock)});
      plan_.sent(i, view.frame);
    }
    write_next();
  }

 private:
  struct Message {
    bool text;
    std::vector<std::uint8_t> bytes;
  };

  void write_next() {
    if (outbox_.empty()) return;
    ws_.text(outbox_.front().text);
    ws_.async_write(net::buffer(outbox_.front().bytes), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return ended(ec, "websocket write");
      self->outbox_.pop_front();
      self->write_next();
    });
  }

  // The page says its width when it is resized: {"width": W}.
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return ended(ec, "websocket read");
      const auto message = nlohmann::json::parse(beast::buffers_to_string(self->buffer_.data()), nullptr,
                                                 /*allow_exceptions=*/false);
      self->buffer_.consume(self->buffer_.size());
      if (message.is_object() && message.contains("width") && message["width"].is_number_unsigned()) {
        self->plan_.resize(message["width"].get<std::uint32_t>());
      }
      self->read();
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  Shared& shared_;
  ConnectionSlot slot_;
  ThumbnailPlan plan_;
  beast::flat_buffer buffer_;
  std::deque<Message> outbox_;  // one tick's messages at most
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Shared& shared) : stream_(std::move(socket)), shared_(shared), slot_(shared.connections) {}

  void read() {
    parser_.emplace();
    parser_->body_limit(kRequestLimit);
    stream_.expires_after(kRequestTime);
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return ended(ec, "http read");
      self->answer_request(self->parser_->release());
    });
  }

 private:
  void answer_request(http::request<http::string_body> request) {
    const auto now = protocol::steady_now_ns();
    const std::string_view target(request.target().data(), request.target().size());
    const std::string cookie(request[http::field::cookie]);
    if (websocket::is_upgrade(request) && target_path(target) == "/ws") {
      if (shared_.gate.admits(cookie, now)) {
        stream_.expires_never();
        const auto width = width_from(query_value(target, "width"));
        std::make_shared<PageSocket>(stream_.release_socket(), shared_, std::move(slot_), width)->start(std::move(request));
        return;
      }
      return respond(request, {.status = 401, .body = nlohmann::json{{"error", "log in first (/login)"}}.dump()});
    }
    const std::string method(request.method_string());
    respond(request, answer(shared_.sampler, shared_.gate,
                            {.method = method, .target = target, .cookie = cookie, .body = request.body()}, now));
  }

  void respond(const http::request<http::string_body>& request, HttpAnswer a) {
    response_ = {};
    response_.version(request.version());
    response_.result(a.status);
    response_.set(http::field::content_type, a.content_type);
    response_.set(http::field::cache_control, "no-store");
    if (!a.location.empty()) response_.set(http::field::location, a.location);
    if (!a.set_cookie.empty()) response_.set(http::field::set_cookie, a.set_cookie);
    response_.body() = std::move(a.body);
    response_.keep_alive(request.keep_alive());
    response_.prepare_payload();
    stream_.expires_after(kRequestTime);
    http::async_write(stream_, response_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return ended(ec, "http write");
      if (!self->response_.keep_alive()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream stream_;
  Shared& shared_;
  ConnectionSlot slot_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  http::response<http::string_body> response_;
};

}  // namespace

struct ConsoleServer::Impl {
  Impl(const ConsoleServerOptions& options, RoomSampler& sampler)
      : shared{sampler, LoginGate(options.token)} {
    beast::error_code ec;
    const auto address = net::ip::make_address(options.listen, ec);
    if (ec) throw std::runtime_error("--listen wants an IP address, got '" + options.listen + "'");
    const tcp::endpoint endpoint(address, options.port);
    const std::string where = options.listen + ":" + std::to_string(options.port);
    acceptor.open(endpoint.protocol());
    acceptor.set_option(net::socket_base::reuse_address(true));
    acceptor.bind(endpoint, ec);
    if (ec == net::error::address_in_use) throw std::runtime_error(where + " is in use (another console or server?)");
    if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
    acceptor.listen(net::socket_base::max_listen_connections);
  }

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted) return;
      if (!ec) {
        if (shared.connections >= kMaxConnections) {
          if (shared.refused++ % 100 == 0) {
            spdlog::warn("console: refused a connection: {} open, the limit ({} refused so far)", shared.connections,
                         shared.refused);
          }
        } else {
          std::make_shared<HttpSession>(std::move(socket), shared)->read();
        }
      }
      accept();
    });
  }

  void tick() {
    shared.sampler.sample(protocol::steady_now_ns());
    const auto clock = push_clock();
    std::erase_if(shared.pages, [](const auto& page) { return page.expired(); });
    for (const auto& page : shared.pages) page.lock()->push(clock);
    timer.expires_at(std::max(timer.expiry() + kTick, std::chrono::steady_clock::now()));
    timer.async_wait([this](beast::error_code ec) {
      if (!ec) tick();
    });
  }

  Shared shared;  // first: the sessions that io's handlers hold count themselves off it when io goes
  net::io_context io{1};
  tcp::acceptor acceptor{io};
  net::steady_timer timer{io};
  net::signal_set signals{io, SIGINT, SIGTERM};
};

ConsoleServer::ConsoleServer(const ConsoleServerOptions& options, RoomSampler& sampler)
    : impl_(std::make_unique<Impl>(options, sampler)) {}

ConsoleServer::~ConsoleServer() = default;

std::uint16_t ConsoleServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void ConsoleServer::run() {
  impl_->signals.async_wait([this](beast::error_code, int signal) {
    spdlog::info("console: signal {}, stopping", signal);
    impl_->io.stop();
  });
  impl_->accept();
  impl_->timer.expires_after(std::chrono::milliseconds(0));
  impl_->tick();
  impl_->io.run();
}

}  // namespace aquapool::console
