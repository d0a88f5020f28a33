#include "client/transport_cli.hpp"

#include <filesystem>

#include <CLI/CLI.hpp>

#include "client/data_files.hpp"
#include "client/server_address.hpp"

namespace aquapool::client {

using protocol::ErrorCode;
using protocol::ProtocolError;

void add_transport_options(CLI::App& app, TransportFlags& flags) {
  add_transport_choice(app, flags);
  app.add_option("--server", flags.server, std::string("tcp: HOST:PORT of aquapoold (default ") + kDefaultServer + ")");
  app.add_option("--token-file", flags.token_file, "file holding the shared secret");
}

void add_transport_choice(CLI::App& app, TransportFlags& flags) {
  app.add_option("--transport", flags.transport, "tcp (through aquapoold) | dds (Cyclone DDS, no server)")
      ->check(CLI::IsMember({"tcp", "dds"}))
      ->capture_default_str();
  app.add_option("--dds-domain", flags.dds_domain, "dds: the DDS domain the pools live in")
      ->check(CLI::Range(0u, 230u))
      ->capture_default_str();
  app.add_option("--dds-config", flags.dds_config, "dds: loopback (default) | lan | a Cyclone DDS XML file");
}

std::string resolve_dds_config(const std::string& name_or_path) {
  const std::string name = name_or_path.empty() ? "loopback" : name_or_path;
  if (name == "loopback" || name == "lan") return data_file("deploy/cyclonedds-" + name + ".xml").string();
  if (!std::filesystem::is_regular_file(name)) {
    throw ProtocolError(ErrorCode::InvalidArgument,
                        "--dds-config '" + name + "' is neither loopback, lan nor a readable file");
  }
  return name;
}

ClientOptions client_options(const TransportFlags& flags) {
  if (flags.transport == "dds") {
    if (!flags.server.empty()) {
      throw ProtocolError(ErrorCode::InvalidArgument, "--server " + flags.server +
                                                          ": --transport dds reaches no server (pools live in DDS "
                                                          "domain " + std::to_string(flags.dds_domain) + ")");
    }
    ClientOptions options;
    options.transport = "dds";
    options.dds_domain = flags.dds_domain;
    options.dds_config = resolve_dds_config(flags.dds_config);
    if (!flags.token_file.empty()) options.token = read_token_file(flags.token_file);
    return options;
  }
  if (flags.transport != "tcp") {
    throw ProtocolError(ErrorCode::InvalidArgument, "--transport '" + flags.transport + "' is neither tcp nor dds");
  }
  auto options = options_for_server(flags.server.empty() ? kDefaultServer : flags.server, flags.token_file);
  options.transport = "tcp";
  return options;
}

std::vector<std::string> transport_args(const TransportFlags& flags, const std::string& server) {
  std::vector<std::string> args{"--transport", flags.transport};
  if (flags.transport == "dds") {
    args.insert(args.end(), {"--dds-domain", std::to_string(flags.dds_domain)});
    if (!flags.dds_config.empty()) args.insert(args.end(), {"--dds-config", flags.dds_config});
  } else {
    args.insert(args.end(), {"--server", server});
  }
  if (!flags.token_file.empty()) args.insert(args.end(), {"--token-file", flags.token_file});
  return args;
}

}  // namespace aquapool::client
