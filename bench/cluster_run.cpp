#include "bench/cluster_run.hpp"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/child_process.hpp"
#include "bench/server_under_test.hpp"
#include "bench/table.hpp"
#include "client/client.hpp"
#include "pools/element_json.hpp"

namespace aquapool::bench {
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

// Writes the config's element list into a pool, element i from entry i.
void write_elements(client::Client& admin, const std::string& pool_name, protocol::PoolKind kind,
                    const json& entries, const std::filesystem::path& path) {
  const auto pool = admin.attach(pool_name);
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

int run_cluster(const ClusterOptions& o) {
  const json config = load_json(o.config);
  const auto& displays = require(config, "displays", o.config);
  const std::filesystem::path root = std::filesystem::absolute(o.config).parent_path().parent_path();
  const std::filesystem::path scene = root / require(config, "scene", o.config).get<std::string>();
  std::filesystem::create_directories(o.out_dir);
  const auto server_config = o.out_dir / "server.json";
  std::ofstream(server_config) << require(config, "server", o.config).dump(1);

  ServerSpec server_spec;
  server_spec.extra_args = {"--config", server_config.string()};
  server_spec.log_file = (o.out_dir / "aquapoold.log").string();
  ServerUnderTest server(server_spec);
  const std::string address = "127.0.0.1:" + std::to_string(server.port());
  std::cout << "aquapoold on " << address << " with the pools of " << o.config.string() << "\n";

  {
    client::ClientOptions admin_options;
    admin_options.port = server.port();
    admin_options.client_name = "cluster-launcher";
    admin_options.role = "admin";
    client::Client admin(admin_options);
    write_elements(admin, "projectors", protocol::PoolKind::Projector, require(config, "projectors", o.config), o.config);
    write_elements(admin, "pipes", protocol::PoolKind::Pipe, require(config, "pipes", o.config), o.config);
  }

  ChildSpec animator;
  animator.program = executable_dir() + "/aquapool-animator";
  animator.args = {"--server", address, "--rate", std::to_string(o.update_hz)};
  animator.log_file = (o.out_dir / "animator.log").string();
  ChildProcess animator_process(animator);

  std::vector<ChildProcess> nodes;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < displays.size(); ++i) {
    names.push_back(displays[i].get<std::string>());
    ChildSpec n;
    n.program = executable_dir() + "/aquapool-node";
    n.args = {"--server", address, "--display", std::to_string(i), "--scene", scene.string(), "--name", names.back(),
              "--fps", std::to_string(o.fps), "--seconds", std::to_string(o.seconds), "--out",
              (o.out_dir / "frames" / names.back()).string(), "--out-every", "15"};
    n.log_file = (o.out_dir / (names.back() + ".log")).string();
    nodes.emplace_back(n);
    std::cout << "node '" << names.back() << "' shows display " << i << "\n";
  }

  Table table({"display", "exit", "frames_written", "last_frame"});
  int failures = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto status = nodes[i].wait(std::chrono::milliseconds(static_cast<int>(o.seconds * 1000) + 30000));
    const int code = status.value_or(nodes[i].stop());
    std::filesystem::path last;
    std::size_t written = 0;
    const auto dir = o.out_dir / "frames" / names[i];
    if (std::filesystem::exists(dir)) {
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++written;
        if (last.empty() || std::filesystem::last_write_time(entry) > std::filesystem::last_write_time(last)) {
          last = entry.path();
        }
      }
    }
    const auto shown = o.out_dir / (names[i] + ".png");
    if (!last.empty()) std::filesystem::copy_file(last, shown, std::filesystem::copy_options::overwrite_existing);
    if (code != 0 || last.empty()) ++failures;
    table.add_row({names[i], std::to_string(code), std::to_string(written), last.empty() ? "-" : shown.string()});
  }
  animator_process.stop();
  table.print(std::cout);
  if (failures > 0) std::cout << failures << " node(s) failed; their logs are in " << o.out_dir.string() << "\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace aquapool::bench
