// aquapoold's limits and metrics against a real process: each breach is refused with
// an error naming the limit, and counted; the counters come back through the Stats
// request, aquapool-ctl stats and the Prometheus endpoint.

#include <gtest/gtest.h>

#include <array>
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <fstream>

#include "client/client.hpp"
#include "protocol/codec.hpp"
#include "tests/support/client_options.hpp"
#include "tests/support/process.hpp"
#include "tests/support/server_process.hpp"
#include "tests/support/server_stats.hpp"

namespace aquapool::client {
namespace {

using boost::asio::ip::tcp;
using test::ServerProcess;

// A client that neither pings (it would add to the counts) nor comes back after a close.
ClientOptions options_for(std::uint16_t port, const std::string& name) {
  auto o = test::client_options(port, "writer", name);
  o.reconnect = false;
  o.clock_sync = false;
  return o;
}

std::uint64_t stat_value(Client& client, const std::string& name) { return test::stat_value(client.stats(), name); }

// Everything the server sends on a connection we never write to, until it closes.
std::vector<std::byte> read_until_closed(std::uint16_t port, std::string_view send = {}) {
  boost::asio::io_context io;
  tcp::socket socket(io);
  socket.connect({boost::asio::ip::address_v4::loopback(), port});
  if (!send.empty()) boost::asio::write(socket, boost::asio::buffer(send.data(), send.size()));
  std::vector<std::byte> bytes;
  std::array<std::byte, 4096> chunk{};
  boost::system::error_code ec;
  while (!ec) {
    const auto n = socket.read_some(boost::asio::buffer(chunk), ec);
    bytes.insert(bytes.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(n));
  }
  return bytes;
}

std::vector<protocol::Envelope> decode_all(std::span<const std::byte> bytes) {
  std::vector<protocol::Envelope> messages;
  while (!bytes.empty()) {
    auto result = protocol::decode(bytes);
    if (result.status != protocol::DecodeStatus::Good) break;
    messages.push_back(std::move(result.envelope));
    bytes = bytes.subspan(result.consumed);
  }
  return messages;
}

const protocol::ErrorMessage* last_error(const std::vector<protocol::Envelope>& messages) {
  if (messages.empty()) return nullptr;
  return std::get_if<protocol::ErrorMessage>(&messages.back().message);
}

TEST(LimitsMetricsIntegrationTest, AHandshakeThatNeverComesTimesOutNamingTheLimit) {
  ServerProcess server({.extra_args = {"--handshake-timeout-ms", "200"}});
  const auto messages = decode_all(read_until_closed(server.port()));  // hang guard: the server closes
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<protocol::Challenge>(messages[0].message));
  const auto* error = last_error(messages);
  ASSERT_NE(error, nullptr);
  EXPECT_EQ(error->code, protocol::ErrorCode::Timeout);
  EXPECT_NE(error->message.find("--handshake-timeout-ms"), std::string::npos) << error->message;

  Client client(options_for(server.port(), "observer"));
  EXPECT_EQ(stat_value(client, "aquapool_limit_breaches_total{limit=\"handshake_timeout_ms\"}"), 1u);
  EXPECT_EQ(stat_value(client, "aquapool_errors_total{code=\"timeout\"}"), 1u);
}

TEST(LimitsMetricsIntegrationTest, AConnectionBeyondTheLimitIsRefusedNamingIt) {
  ServerProcess server({.extra_args = {"--max-connections", "1"}});
  Client first(options_for(server.port(), "first"));
  const auto messages = decode_all(read_until_closed(server.port()));
  const auto* error = last_error(messages);
  ASSERT_NE(error, nullptr);
  EXPECT_EQ(error->code, protocol::ErrorCode::LimitExceeded);
  EXPECT_NE(error->message.find("--max-connections"), std::string::npos) << error->message;
  EXPECT_EQ(stat_value(first, "aquapool_limit_breaches_total{limit=\"max_connections\"}"), 1u);
  EXPECT_EQ(stat_value(first, "aquapool_connections_refused_total"), 1u);
}

TEST(LimitsMetricsIntegrationTest, StatsCountCommitsBytesAndErrorsByCode) {
  ServerProcess server;
  Client client(options_for(server.port(), "counter"));
  const auto pool = client.allocate("p", protocol::PoolKind::Data, 2, 4);
  for (int i = 0; i < 3; ++i) client.write_element(pool, 0, protocol::Bytes(4, std::byte{1}));
  EXPECT_THROW(client.write_element(pool, 5, protocol::Bytes(4)), protocol::ProtocolError);
  EXPECT_EQ(stat_value(client, "aquapool_commits_total"), 3u);
  EXPECT_EQ(stat_value(client, "aquapool_errors_total{code=\"index_out_of_range\"}"), 1u);
  EXPECT_EQ(stat_value(client, "aquapool_connections_open"), 1u);
  EXPECT_GT(stat_value(client, "aquapool_bytes_in_total"), 0u);
}

TEST(LimitsMetricsIntegrationTest, CtlStatsPrintsTheCounters) {
  ServerProcess server;
  {
    Client client(options_for(server.port(), "writer"));
    const auto pool = client.allocate("p", protocol::PoolKind::Data, 1, 4);
    client.write_element(pool, 0, protocol::Bytes(4));
  }
  const auto run = test::run({AQUAPOOL_CTL_PATH, "--server", "127.0.0.1:" + std::to_string(server.port()), "stats"});
  const auto& output = run.output;
  ASSERT_EQ(run.exit_code, 0) << output;
  EXPECT_NE(output.find("\naquapool_commits_total 1\n"), std::string::npos) << output;
  EXPECT_NE(output.find("aquapool_journal_unsynced_bytes 0\n"), std::string::npos) << output;
}

class PrometheusIntegrationTest : public ::testing::Test {
 protected:
  std::filesystem::path port_file = std::filesystem::temp_directory_path() /
                                    ("aquapool-metrics-" + std::to_string(::getpid()) + ".port");
  ServerProcess server{{.extra_args = {"--metrics-port", "0", "--metrics-port-file", port_file.string()}}};
  std::uint16_t metrics_port = [this] {
    std::ifstream in(port_file);
    int port = 0;
    in >> port;
    return static_cast<std::uint16_t>(port);
  }();

  void TearDown() override { std::filesystem::remove(port_file); }

  std::string get(const std::string& request) {
    const auto bytes = read_until_closed(metrics_port, request);
    return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
};

TEST_F(PrometheusIntegrationTest, ServesTheTextFormatOnLoopback) {
  ASSERT_NE(metrics_port, 0);
  {
    Client client(options_for(server.port(), "writer"));
    const auto pool = client.allocate("p", protocol::PoolKind::Data, 1, 4);
    client.write_element(pool, 0, protocol::Bytes(4));
    client.write_element(pool, 0, protocol::Bytes(4));
  }
  const auto response = get("GET /metrics HTTP/1.1\r\nHost: localhost\r\n\r\n");
  EXPECT_EQ(response.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << response;
  EXPECT_NE(response.find("Content-Type: text/plain"), std::string::npos) << response;
  EXPECT_NE(response.find("# TYPE aquapool_commits_total counter\naquapool_commits_total 2\n"), std::string::npos)
      << response;
  EXPECT_NE(response.find("# TYPE aquapool_connections_open gauge\n"), std::string::npos) << response;
}

TEST_F(PrometheusIntegrationTest, AnswersOtherPathsAndGarbageWithoutCrashing) {
  // The status code, whichever HTTP version the exposer answers with.
  const auto status = [](const std::string& response) { return response.substr(response.find(' ') + 1, 3); };
  EXPECT_EQ(status(get("GET / HTTP/1.0\r\n\r\n")), "404");
  EXPECT_EQ(status(get(std::string(8192, 'x') + "\r\n\r\n")), "400");
  EXPECT_EQ(status(get("GET /metrics HTTP/1.0\r\n\r\n")), "200");  // still serving
}

#ifdef AQUAPOOL_PROMTOOL_PATH
// Prometheus's own linter on the endpoint's text, with every family present (an error
// by code among them): names, types, HELP lines and base units (seconds, not
// microseconds) as Prometheus wants them.
TEST_F(PrometheusIntegrationTest, PassesPromtoolsCheck) {
  {
    Client client(options_for(server.port(), "writer"));
    const auto pool = client.allocate("p", protocol::PoolKind::Data, 1, 4);
    client.write_element(pool, 0, protocol::Bytes(4));
    EXPECT_THROW(client.write_element(pool, 7, protocol::Bytes(4)), protocol::ProtocolError);
  }
  const auto response = get("GET /metrics HTTP/1.0\r\n\r\n");
  const auto body = response.find("\r\n\r\n");
  ASSERT_NE(body, std::string::npos) << response;
  const auto dir = test::make_temp_directory("aquapool-promtool");
  std::ofstream(dir / "metrics.txt") << response.substr(body + 4);
  // promtool reads the text on its standard input only.
  const auto run = test::run({"/bin/sh", "-c", std::string(AQUAPOOL_PROMTOOL_PATH) + " check metrics < " + (dir / "metrics.txt").string()});
  std::filesystem::remove_all(dir);
  EXPECT_NE(response.find("aquapool_errors_total{code=\"index_out_of_range\"} 1\n"), std::string::npos) << response;
  EXPECT_NE(response.find("aquapool_restore_seconds "), std::string::npos) << response;
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output, "") << "promtool's findings:\n" << run.output;
}
#endif

}  // namespace
}  // namespace aquapool::client
