#include "bench/harness/room.hpp"

#include <fstream>
#include <iostream>

#include "client/client.hpp"
#include "pools/element_json.hpp"

namespace aquapool::bench::harness {
namespace {

using nlohmann::json;

json load_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read cluster config " + path.string());
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(path.string() + ": not JSON: " + e.what());
  }
}

const json& require(const json& config, const char* field, const std::filesystem::path& path) {
  if (!config.contains(field)) throw std::runtime_error(path.string() + ": missing field '" + field + "'");
  return config.at(field);
}

// Writes the config's element list into a pool, element i from entry i. Over TCP the
// server config declares the pool; over DDS the writer allocates it.
void write_elements(client::Client& admin, const std::string& pool_name, protocol::PoolKind kind,
                    const json& entries, const std::filesystem::path& path, bool allocate) {
  if (allocate && (!entries.is_array() || entries.empty())) {
    throw std::runtime_error(path.string() + ": '" + pool_name + "' must list its elements");
  }
  const auto pool = allocate ? admin.allocate(pool_name, kind, static_cast<std::uint32_t>(entries.size())) : admin.attach(pool_name);
  if (!entries.is_array() || entries.size() != pool.element_count()) {
    throw std::runtime_error(path.string() + ": '" + pool_name + "' must list " +
                             std::to_string(pool.element_count()) + " elements, as the server config declares");
  }
  const protocol::Bytes zero(pool.element_size(), std::byte{0});
  std::vector<protocol::ElementRange> ranges;
  for (std::uint32_t i = 0; i < entries.size(); ++i) {
    try {
      ranges.push_back({i, 1, pools::element_from_json(kind, entries[i], zero)});
    } catch (const protocol::ProtocolError& e) {
      throw std::runtime_error(path.string() + ": " + pool_name + "[" + std::to_string(i) + "]: " + e.what());
    }
  }
  admin.write(pool, std::move(ranges));
}

}  // namespace

Room::Room(const RoomSpec& spec) : spec_(spec), config_(load_json(spec.config)) {
  const auto& path = spec.config;
  for (const auto& d : require(config_, "displays", path)) displays_.push_back(d.get<std::string>());
  const std::filesystem::path root = std::filesystem::absolute(path).parent_path().parent_path();
  scene_ = root / require(config_, "scene", path).get<std::string>();
  const auto& pipes = require(config_, "pipes", path);
  const auto& projectors = require(config_, "projectors", path);
  for (std::size_t i = 0; i < displays_.size() && i < pipes.size(); ++i) {
    const auto projector = pipes[i]["channels"][0].value("projector", 0u);
    display_sensors_.push_back(projector < projectors.size() ? projectors[projector].value("sensor", -1) : -1);
  }

  std::filesystem::create_directories(spec.out_dir);
  const bool dds = spec.transport.transport == "dds";
  if (dds) {
    address_ = "DDS domain " + std::to_string(spec.transport.dds_domain);
    transport_args_ = client::transport_args(spec.transport, "");
    auto options = client::client_options(spec.transport);
    options.client_name = "cluster-launcher";
    options.role = "admin";
    publisher_ = std::make_unique<client::Client>(options);
    write_elements(*publisher_, "projectors", protocol::PoolKind::Projector, projectors, path, true);
    write_elements(*publisher_, "pipes", protocol::PoolKind::Pipe, pipes, path, true);
  } else {
    const auto server_config = spec.out_dir / "server.json";
    std::ofstream(server_config) << require(config_, "server", path).dump(1);
    ServerSpec server_spec;
    server_spec.extra_args = {"--config", server_config.string()};
    server_spec.log_file = (spec.out_dir / "aquapoold.log").string();
    server_.emplace(server_spec);
    address_ = "127.0.0.1:" + std::to_string(server_->port());
    transport_args_ = client::transport_args(spec.transport, address_);
    client::ClientOptions admin_options;
    admin_options.port = server_->port();
    admin_options.client_name = "cluster-launcher";
    admin_options.role = "admin";
    client::Client admin(admin_options);
    write_elements(admin, "projectors", protocol::PoolKind::Projector, projectors, path, false);
    write_elements(admin, "pipes", protocol::PoolKind::Pipe, pipes, path, false);
  }

  ChildSpec animator;
  animator.program = executable_dir() + "/aquapool-animator";
  animator.args = {"--rate", std::to_string(spec.update_hz)};
  animator.args.insert(animator.args.end(), transport_args_.begin(), transport_args_.end());
  animator.log_file = (spec.out_dir / "animator.log").string();
  animator_.emplace(animator);

  if (config_.contains("tracking")) {
    ChildSpec tracker;
    tracker.program = executable_dir() + "/aquapool-tracker";
    tracker.args = transport_args_;
    tracker.args.insert(tracker.args.end(), {"walk", "--config", std::filesystem::absolute(path).string()});
    tracker.log_file = (spec.out_dir / "tracker.log").string();
    tracker_.emplace(tracker);
    // Nodes look for the sensor pool once, at start; over DDS it exists only once the
    // tracker has published it, so wait for that (bounded by the request timeout).
    if (publisher_) publisher_->attach(config_["tracking"].value("pool", std::string("sensors")));
  }
}

ChildSpec Room::node_spec(std::size_t display, const std::vector<std::string>& extra) const {
  ChildSpec n;
  n.program = executable_dir() + "/aquapool-node";
  n.args = {"--display", std::to_string(display), "--scene", scene_.string(), "--name", displays_.at(display)};
  n.args.insert(n.args.end(), transport_args_.begin(), transport_args_.end());
  n.args.insert(n.args.end(), extra.begin(), extra.end());
  n.log_file = (spec_.out_dir / (displays_.at(display) + ".log")).string();
  return n;
}

}  // namespace aquapool::bench::harness
