#pragma once
// aquapool-console's one port: HTTP (http_routes.hpp) and the page's WebSocket (/ws,
// websocket_push.hpp), on one I/O thread with Boost.Beast. Ten times a second it
// samples the room (room_sampler.hpp) and pushes to each page what changed; a page
// whose previous push is still being written skips that tick (the newest frame is
// sent next time), so a slow browser never queues more than one tick.
//
// Bounded: kMaxConnections at once (HTTP and WebSocket together; more are closed at
// accept and counted), requests of 64 KiB, 10 s to send a request; a page is pinged
// and dropped when it has not answered for 20 s.
//
// run() blocks until SIGINT or SIGTERM. Beast stays inside console_server.cpp.

#include <cstdint>
#include <memory>
#include <string>

#include "console/login_gate.hpp"
#include "console/room_sampler.hpp"

namespace aquapool::console {

struct ConsoleServerOptions {
  std::string listen = "127.0.0.1";
  std::uint16_t port = 7480;  // 0: any free port (the log line says which)
  std::string token;          // empty: no login (loopback only, main checks)
};

class ConsoleServer {
 public:
  static constexpr std::size_t kMaxConnections = 64;

  // Binds the port; throws std::runtime_error naming the address when it cannot
  // ("127.0.0.1:7480 is in use").
  ConsoleServer(const ConsoleServerOptions& options, RoomSampler& sampler);
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  std::uint16_t port() const;
  void run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aquapool::console
