#include "console/http_routes.hpp"

#include <nlohmann/json.hpp>

#include "console/page.hpp"

namespace aquapool::console {
namespace {

using nlohmann::json;

HttpAnswer error(unsigned status, const std::string& message) {
  return {.status = status, .body = json{{"error", message}}.dump()};
}

HttpAnswer log_in(LoginGate& gate, std::string_view body, std::int64_t now_ns) {
  const auto request = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!request.is_object()) return error(400, "a login wants a JSON object {nonce, client_nonce, proof}");
  for (const char* field : {"nonce", "client_nonce", "proof"}) {
    if (!request.contains(field) || !request[field].is_string()) {
      return error(400, std::string("a login wants '") + field + "' as a hex string");
    }
  }
  const auto session = gate.log_in(request["nonce"].get<std::string>(), request["client_nonce"].get<std::string>(),
                                   request["proof"].get<std::string>(), now_ns);
  if (!session) return error(403, "login refused: the proof does not match a fresh challenge and the token");
  return {.body = json{{"logged_in", true}}.dump(),
          .set_cookie = std::string(kSessionCookie) + "=" + *session + "; Path=/; HttpOnly; SameSite=Strict"};
}

HttpAnswer frame_jpeg(RoomSampler& sampler, std::string_view name) {
  const auto index = sampler.find(name);
  if (!index) return error(404, "no display '" + std::string(name) + "' in the room");
  const auto jpeg = sampler.thumbnail(*index, UINT32_MAX);
  if (!jpeg) return error(503, "display '" + std::string(name) + "' has shown no frame yet");
  return {.content_type = "image/jpeg", .body = std::string(jpeg->begin(), jpeg->end())};
}

}  // namespace

std::string_view target_path(std::string_view target) { return target.substr(0, target.find('?')); }

std::string_view query_value(std::string_view target, std::string_view name) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return {};
  for (std::string_view rest = target.substr(q + 1); !rest.empty();) {
    const auto end = std::min(rest.find('&'), rest.size());
    const auto pair = rest.substr(0, end);
    if (pair.size() > name.size() && pair.starts_with(name) && pair[name.size()] == '=') {
      return pair.substr(name.size() + 1);
    }
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  return {};
}

HttpAnswer answer(RoomSampler& sampler, LoginGate& gate, const HttpRequestView& request, std::int64_t now_ns) {
  const auto path = target_path(request.target);
  if (path == "/api/login") {
    if (request.method == "POST") return log_in(gate, request.body, now_ns);
    if (request.method == "GET") return {.body = json{{"nonce", gate.challenge(now_ns)}}.dump()};
    return error(405, std::string(request.method) + " " + std::string(path) + " is not answered here");
  }
  if (request.method != "GET") return error(405, std::string(request.method) + " " + std::string(path) + " is not answered here");
  if (path == "/login") return {.content_type = "text/html; charset=utf-8", .body = std::string(login_page())};
  if (!gate.admits(request.cookie, now_ns)) {
    if (path == "/") return {.status = 303, .content_type = "text/plain", .body = "log in first", .location = "/login"};
    return error(401, "log in first (/login): this console needs the room's token");
  }
  if (path == "/") return {.content_type = "text/html; charset=utf-8", .body = std::string(console_page())};
  if (path == "/api/displays") return {.body = sampler.displays_json().dump()};
  if (path == "/api/room") return {.body = sampler.room().config.dump(1)};
  constexpr std::string_view kDisplays = "/api/displays/", kFrame = "/frame.jpg";
  if (path.starts_with(kDisplays) && path.ends_with(kFrame) && path.size() > kDisplays.size() + kFrame.size()) {
    return frame_jpeg(sampler, path.substr(kDisplays.size(), path.size() - kDisplays.size() - kFrame.size()));
  }
  return error(404, "nothing at " + std::string(path));
}

}  // namespace aquapool::console
