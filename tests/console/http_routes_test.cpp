#include "console/http_routes.hpp"

#include <gtest/gtest.h>

#include "protocol/auth_proof.hpp"
#include "tests/console/fake_display_source.hpp"

namespace aquapool::console {
namespace {

using nlohmann::json;

constexpr std::int64_t kNow = 5'000'000'000;

struct Fixture {
  FakeDisplaySource source;
  RoomSampler sampler{ConsoleRoom{.displays = {{.name = "left"}, {.name = "right"}},
                                  .columns = 2,
                                  .config = {{"displays", {"left", "right"}}}},
                      source};
};

TEST(HttpRoutesTest, EachRouteAnswersWhatTheApiSays) {
  Fixture f;
  LoginGate open("");
  f.source.show("left", 7, kNow, 70);
  f.sampler.sample(kNow);
  const struct {
    const char* target;
    unsigned status;
    const char* content_type;
    const char* body_starts;
  } cases[] = {
      {"/", 200, "text/html; charset=utf-8", "<!doctype html>"},
      {"/?anything", 200, "text/html; charset=utf-8", "<!doctype html>"},
      {"/api/room", 200, "application/json", "{"},
      {"/api/displays", 200, "application/json", "{"},
      {"/api/displays/left/frame.jpg", 200, "image/jpeg", "\xFF\xD8"},
      {"/api/displays/right/frame.jpg", 503, "application/json", R"({"error":"display 'right' has shown no frame yet"})"},
      {"/api/displays/up/frame.jpg", 404, "application/json", R"({"error":"no display 'up' in the room"})"},
      {"/api/displays//frame.jpg", 404, "application/json", R"({"error":"nothing at /api/displays//frame.jpg"})"},
      {"/favicon.ico", 404, "application/json", R"({"error":"nothing at /favicon.ico"})"},
  };
  for (const auto& c : cases) {
    const auto a = answer(f.sampler, open, {.target = c.target}, kNow);
    EXPECT_EQ(a.status, c.status) << c.target;
    EXPECT_EQ(a.content_type, c.content_type) << c.target;
    EXPECT_EQ(a.body.rfind(c.body_starts, 0), 0u) << c.target << ": " << a.body.substr(0, 80);
  }
  EXPECT_EQ(answer(f.sampler, open, {.method = "DELETE", .target = "/api/room"}, kNow).status, 405u);
  const auto displays = json::parse(answer(f.sampler, open, {.target = "/api/displays"}, kNow).body);
  EXPECT_EQ(displays["displays"][0]["frame"], 7);
  EXPECT_EQ(displays["displays"][1]["problem"], "not set");
  EXPECT_EQ(json::parse(answer(f.sampler, open, {.target = "/api/room"}, kNow).body),
            json({{"displays", {"left", "right"}}}));
}

std::string hex(const std::array<std::uint8_t, 32>& bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (const auto b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

protocol::Nonce nonce_from(const std::string& h) {
  protocol::Nonce n{};
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = static_cast<std::uint8_t>(std::stoi(h.substr(2 * i, 2), nullptr, 16));
  return n;
}

TEST(HttpRoutesTest, WithATokenTheRoomIsShownOnlyAfterALogin) {
  Fixture f;
  LoginGate gate("token");
  EXPECT_EQ(answer(f.sampler, gate, {.target = "/api/displays"}, kNow).status, 401u);
  const auto page = answer(f.sampler, gate, {.target = "/"}, kNow);
  EXPECT_EQ(page.status, 303u);
  EXPECT_EQ(page.location, "/login");
  EXPECT_EQ(answer(f.sampler, gate, {.target = "/login"}, kNow).status, 200u);

  const auto nonce = json::parse(answer(f.sampler, gate, {.target = "/api/login"}, kNow).body)["nonce"].get<std::string>();
  protocol::Nonce client{};
  client.fill(9);
  const auto proof = protocol::client_proof("token", nonce_from(nonce), client, kLoginName, kLoginRole);
  const std::string body = json{{"nonce", nonce}, {"client_nonce", hex(client)}, {"proof", hex(proof)}}.dump();
  const auto login = answer(f.sampler, gate, {.method = "POST", .target = "/api/login", .body = body}, kNow);
  ASSERT_EQ(login.status, 200u) << login.body;
  ASSERT_EQ(login.set_cookie.rfind("aquapool_console=", 0), 0u);
  const std::string cookie = "other=1; " + login.set_cookie.substr(0, login.set_cookie.find(';'));
  EXPECT_EQ(answer(f.sampler, gate, {.target = "/api/displays", .cookie = cookie}, kNow).status, 200u);
  // The same proof again: the nonce has been used.
  EXPECT_EQ(answer(f.sampler, gate, {.method = "POST", .target = "/api/login", .body = body}, kNow).status, 403u);
}

TEST(HttpRoutesTest, AMalformedLoginNamesWhatIsMissing) {
  Fixture f;
  LoginGate gate("token");
  const struct {
    const char* body;
    unsigned status;
    const char* error;
  } cases[] = {
      {"not json", 400, "a login wants a JSON object {nonce, client_nonce, proof}"},
      {R"({"client_nonce": "00", "proof": "00"})", 400, "a login wants 'nonce' as a hex string"},
      {R"({"nonce": "00", "client_nonce": 1, "proof": "00"})", 400, "a login wants 'client_nonce' as a hex string"},
      {R"({"nonce": "00", "client_nonce": "00", "proof": "00"})", 403,
       "login refused: the proof does not match a fresh challenge and the token"},
  };
  for (const auto& c : cases) {
    const auto a = answer(f.sampler, gate, {.method = "POST", .target = "/api/login", .body = c.body}, kNow);
    EXPECT_EQ(a.status, c.status) << c.body;
    EXPECT_EQ(json::parse(a.body)["error"], c.error) << c.body;
  }
}

TEST(HttpRoutesTest, QueryValuesAndPaths) {
  EXPECT_EQ(target_path("/ws?width=320"), "/ws");
  EXPECT_EQ(query_value("/ws?width=320", "width"), "320");
  EXPECT_EQ(query_value("/ws?a=1&width=64", "width"), "64");
  EXPECT_EQ(query_value("/ws?widths=64", "width"), "");
  EXPECT_EQ(query_value("/ws", "width"), "");
}

}  // namespace
}  // namespace aquapool::console
