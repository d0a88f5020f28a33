#pragma once
// What the console answers to each HTTP request, apart from the WebSocket upgrade:
//
//   GET  /                               the page (console/page.hpp)
//   GET  /api/displays                   JSON: one object per display (display_view.hpp)
//                                        and the room's out-of-step counts
//   GET  /api/displays/NAME/frame.jpg    the display's newest frame, full size
//   GET  /api/room                       the room config as written
//   GET  /login, GET|POST /api/login     the login page and its challenge (login_gate.hpp)
//
// When the gate requires a login, everything but the login routes answers 401 (the
// page: a redirect to /login) without a session cookie. Errors are JSON objects with
// an "error" field naming what was asked for.
//
// Socket-free: a request is a value, an answer is a value. Runs on the console's I/O
// thread (it may encode a JPEG).

#include <cstdint>
#include <string>
#include <string_view>

#include "console/login_gate.hpp"
#include "console/room_sampler.hpp"

namespace aquapool::console {

struct HttpRequestView {
  std::string_view method = "GET";
  std::string_view target = "/";  // path and query
  std::string_view cookie{};      // the Cookie header
  std::string_view body{};
};

struct HttpAnswer {
  unsigned status = 200;
  std::string content_type = "application/json";
  std::string body{};
  std::string location{};    // for a redirect
  std::string set_cookie{};  // after a login
};

HttpAnswer answer(RoomSampler& sampler, LoginGate& gate, const HttpRequestView& request, std::int64_t now_ns);

// The path of a target without its query ("/ws?width=320" → "/ws").
std::string_view target_path(std::string_view target);
// The value of query parameter `name` in a target; empty when absent.
std::string_view query_value(std::string_view target, std::string_view name);

}  // namespace aquapool::console
