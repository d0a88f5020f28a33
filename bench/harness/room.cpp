#include "bench/harness/room.hpp"

#include <fstream>
#include <iostream>

#include "client/client.hpp"
#include "room/room_plan.hpp"
#include "room/room_pools.hpp"

namespace aquapool::bench::harness {

Room::Room(const RoomSpec& spec) : spec_(spec), config_(room::load_room_config(spec.config)) {
  const auto& path = spec.config;
  for (const auto& display : config_.displays) {
    displays_.push_back(display.name);
    const auto& channel = config_.pipes.at(display.pipe).channels[0];
    display_sensors_.push_back(config_.projectors.at(channel.projector).sensor);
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
    room::write_room_pools(*publisher_, config_, room::RoomPools::Allocate);
  } else {
    const auto server_config = spec.out_dir / "server.json";
    std::ofstream(server_config) << config_.server.dump(1);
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
    room::write_room_pools(admin, config_, room::RoomPools::Attach);
  }

  ChildSpec animator;
  animator.program = executable_dir() + "/aquapool-animator";
  animator.args = transport_args_;
  const auto rate = room::animator_args(spec.update_hz);
  animator.args.insert(animator.args.end(), rate.begin(), rate.end());
  animator.log_file = (spec.out_dir / "animator.log").string();
  animator_.emplace(animator);

  if (config_.tracking) {
    ChildSpec tracker;
    tracker.program = executable_dir() + "/aquapool-tracker";
    tracker.args = transport_args_;
    const auto walk = room::tracker_args(std::filesystem::absolute(path));
    tracker.args.insert(tracker.args.end(), walk.begin(), walk.end());
    tracker.log_file = (spec.out_dir / "tracker.log").string();
    tracker_.emplace(tracker);
    // Nodes look for the sensor pool once, at start; over DDS it exists only once the
    // tracker has published it, so wait for that (bounded by the request timeout).
    if (publisher_) publisher_->attach(config_.tracking->value("pool", std::string("sensors")));
  }
}

ChildSpec Room::node_spec(std::size_t display, const std::vector<std::string>& extra) const {
  ChildSpec n;
  n.program = executable_dir() + "/aquapool-node";
  n.args = room::node_args(config_, static_cast<std::uint32_t>(display));
  n.args.insert(n.args.end(), transport_args_.begin(), transport_args_.end());
  n.args.insert(n.args.end(), extra.begin(), extra.end());
  n.log_file = (spec_.out_dir / (displays_.at(display) + ".log")).string();
  return n;
}

}  // namespace aquapool::bench::harness
