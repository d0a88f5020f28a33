// The command-line flags every client binary shares (client/transport_cli.hpp).

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>

#include "client/transport_cli.hpp"

namespace aquapool::client {
namespace {

using protocol::ErrorCode;
using protocol::ProtocolError;

TransportFlags parse(std::vector<std::string> args) {
  CLI::App app{"test"};
  TransportFlags flags;
  add_transport_options(app, flags);
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
  return flags;
}

ProtocolError refusal(const TransportFlags& flags) {
  try {
    client_options(flags);
  } catch (const ProtocolError& e) {
    return e;
  }
  return ProtocolError(ErrorCode::Internal, "(nothing thrown)");
}

TEST(TransportCliTest, TcpIsTheDefaultAndReadsTheServerAddress) {
  const auto defaults = client_options(parse({}));
  EXPECT_EQ(defaults.transport, "tcp");
  EXPECT_EQ(defaults.host, "127.0.0.1");
  EXPECT_EQ(defaults.port, 7400);
  const auto given = client_options(parse({"--server", "[::1]:7411"}));
  EXPECT_EQ(given.host, "::1");
  EXPECT_EQ(given.port, 7411);
}

TEST(TransportCliTest, DdsConfigNamesResolveToTheFilesInDeploy) {
  for (const std::string name : {"loopback", "lan"}) {
    const auto options = client_options(parse({"--transport", "dds", "--dds-config", name, "--dds-domain", "7"}));
    EXPECT_EQ(options.transport, "dds");
    EXPECT_EQ(options.dds_domain, 7u);
    EXPECT_EQ(std::filesystem::path(options.dds_config).filename(), "cyclonedds-" + name + ".xml");
    EXPECT_TRUE(std::filesystem::is_regular_file(options.dds_config)) << options.dds_config;
  }
  EXPECT_EQ(std::filesystem::path(client_options(parse({"--transport", "dds"})).dds_config).filename(),
            "cyclonedds-loopback.xml");
}

TEST(TransportCliTest, BadCombinationsAreRefusedNamingTheFlag) {
  const struct {
    std::vector<std::string> args;
    std::string named;
  } cases[] = {
      {{"--transport", "dds", "--server", "10.0.0.1:7400"}, "--server 10.0.0.1:7400"},
      {{"--transport", "dds", "--dds-config", "/no/such/cyclone.xml"}, "--dds-config '/no/such/cyclone.xml'"},
      {{"--server", "nohostport"}, "--server wants HOST:PORT"},
      {{"--server", "127.0.0.1:0"}, "--server port '0'"},
      {{"--transport", "dds", "--token-file", "/no/such/token"}, "/no/such/token"},
  };
  for (const auto& c : cases) {
    const auto e = refusal(parse(c.args));
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << c.named << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(c.named), std::string::npos) << e.what();
  }
}

TEST(TransportCliTest, UnknownTransportIsAParseError) {
  EXPECT_THROW(parse({"--transport", "udp"}), CLI::ValidationError);
  // DDSI puts domain d on UDP ports from 7400 + 250 d: past 230 they run out.
  EXPECT_THROW(parse({"--dds-domain", "231"}), CLI::ValidationError);
}

TEST(TransportCliTest, ChildArgumentsCarryTheSameChoice) {
  TransportFlags dds;
  dds.transport = "dds";
  dds.dds_domain = 12;
  dds.dds_config = "lan";
  EXPECT_EQ(transport_args(dds, "127.0.0.1:7400"),
            (std::vector<std::string>{"--transport", "dds", "--dds-domain", "12", "--dds-config", "lan"}));
  const TransportFlags tcp;
  EXPECT_EQ(transport_args(tcp, "127.0.0.1:7401"),
            (std::vector<std::string>{"--transport", "tcp", "--server", "127.0.0.1:7401"}));
  // What a child parses back is what the parent chose.
  const auto round_trip = client_options(parse(transport_args(dds, "")));
  EXPECT_EQ(round_trip.dds_domain, 12u);
  EXPECT_EQ(std::filesystem::path(round_trip.dds_config).filename(), "cyclonedds-lan.xml");
}

}  // namespace
}  // namespace aquapool::client
