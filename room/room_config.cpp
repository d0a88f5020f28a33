#include "room/room_config.hpp"

#include <fstream>
#include <set>
#include <string_view>

#include "agent/plain_name.hpp"
#include "pools/element_json.hpp"
#include "protocol/error.hpp"
#include "render/camera.hpp"
#include "render/error.hpp"
#include "server/server_config.hpp"

namespace aquapool::room {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw RoomConfigError(path + ": " + problem);
}

std::string at(const std::string& path, std::size_t index) { return path + "[" + std::to_string(index) + "]"; }

// Fields whose name starts with "_" are comments.
void check_fields(const json& object, const std::string& path, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : object.items()) {
    if (key.starts_with('_')) continue;
    bool found = false;
    for (const auto k : known) found = found || key == k;
    if (!found) fail(path.empty() ? key : path + "." + key, "unknown field");
  }
}

// `written` may hold only fields that `canonical` (the element written back as JSON,
// every field present) has, objects in arrays compared pairwise.
void check_element_fields(const json& written, const json& canonical, const std::string& path) {
  if (written.is_object() && canonical.is_object()) {
    for (const auto& [key, value] : written.items()) {
      if (key.starts_with('_')) continue;
      if (!canonical.contains(key)) fail(path + "." + key, "unknown field");
      check_element_fields(value, canonical.at(key), path + "." + key);
    }
  } else if (written.is_array() && canonical.is_array()) {
    for (std::size_t i = 0; i < written.size() && i < canonical.size(); ++i) {
      check_element_fields(written[i], canonical[i], at(path, i));
    }
  }
}

const std::string& string_field(const json& object, const std::string& path, const char* field) {
  const std::string where = path.empty() ? field : path + "." + field;
  if (!object.contains(field)) fail(where, "missing");
  const json& value = object.at(field);
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) fail(where, "must be a non-empty string");
  return value.get_ref<const std::string&>();
}

const json& array_field(const json& object, const char* field) {
  if (!object.contains(field)) fail(field, "missing");
  const json& value = object.at(field);
  if (!value.is_array() || value.empty()) fail(field, "must be a non-empty array");
  return value;
}

std::vector<Host> parse_hosts(const json& room) {
  if (!room.contains("hosts")) return {{kDefaultHost, kDefaultAgent}};
  const json& hosts = array_field(room, "hosts");
  std::vector<Host> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    const std::string path = at("hosts", i);
    if (!hosts[i].is_object()) fail(path, "must be an object with name and agent");
    check_fields(hosts[i], path, {"name", "agent"});
    Host host{string_field(hosts[i], path, "name"), string_field(hosts[i], path, "agent")};
    if (!names.insert(host.name).second) fail(path + ".name", "'" + host.name + "' names another host too");
    const auto colon = host.agent.rfind(':');
    const std::string port = colon == std::string::npos ? "" : host.agent.substr(colon + 1);
    if (colon == 0 || port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
        std::stoul(port) == 0 || std::stoul(port) > 65535) {
      fail(path + ".agent", "'" + host.agent + "' is not HOST:PORT with a port of 1..65535");
    }
    out.push_back(std::move(host));
  }
  return out;
}

const std::string& known_host(const std::vector<Host>& hosts, const std::string& name, const std::string& path) {
  for (const auto& host : hosts) {
    if (host.name == name) return host.name;
  }
  fail(path, "no host '" + name + "' in hosts");
}

std::vector<Display> parse_displays(const json& room, const std::vector<Host>& hosts) {
  const json& displays = array_field(room, "displays");
  std::vector<Display> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < displays.size(); ++i) {
    const std::string path = at("displays", i);
    Display display;
    display.pipe = static_cast<std::uint32_t>(i);
    display.host = hosts.front().name;
    if (displays[i].is_string()) {
      display.name = displays[i].get<std::string>();
      if (display.name.empty()) fail(path, "must be a non-empty name");
    } else if (displays[i].is_object()) {
      check_fields(displays[i], path, {"name", "host"});
      display.name = string_field(displays[i], path, "name");
      if (displays[i].contains("host")) {
        display.host = known_host(hosts, string_field(displays[i], path, "host"), path + ".host");
      }
    } else {
      fail(path, "must be a name or an object with name and host");
    }
    // A display's name is its node's name on its agent and its log's file name.
    if (!agent::is_plain_name(display.name)) {
      fail(path, "'" + display.name + "' is not 1 to 64 letters, digits, '.', '_' or '-' (not starting with '.')");
    }
    for (const auto reserved : {"aquapoold", "animator", "tracker"}) {
      if (display.name == reserved) fail(path, "'" + display.name + "' is the name of the room's " + reserved + " process");
    }
    if (!names.insert(display.name).second) fail(path, "'" + display.name + "' names another display too");
    out.push_back(std::move(display));
  }
  return out;
}

const server::PoolDeclaration& declared(const server::ServerConfig& server, const std::string& name,
                                        protocol::PoolKind kind) {
  for (const auto& pool : server.pools) {
    if (pool.name != name) continue;
    if (pool.kind != kind) fail("server.pools", "'" + name + "' must be a " + std::string(pools::kind_name(kind)) + " pool");
    return pool;
  }
  fail("server.pools", "declares no " + std::string(pools::kind_name(kind)) + " pool '" + name + "'");
}

// A field the room leaves out keeps the element's default (pools/elements.hpp).
template <typename Element>
Element parse_element(protocol::PoolKind kind, const json& written, const std::string& path,
                      Element (*decode)(std::span<const std::byte>)) {
  const protocol::Bytes defaults = pools::encode(Element{});
  protocol::Bytes bytes;
  try {
    bytes = pools::element_from_json(kind, written, defaults);
  } catch (const protocol::ProtocolError& e) {
    fail(path, e.what());
  }
  check_element_fields(written, pools::element_to_json(kind, bytes), path);
  return decode(bytes);
}

void check_camera(const pools::ProjectorElement& projector, pools::Eye eye, const std::string& path) {
  try {
    (void)render::make_camera(projector, eye);
  } catch (const render::CameraError& e) {
    fail(path, e.what());
  }
}

std::string size_of(std::uint32_t width, std::uint32_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

void check_pipe(const pools::PipeElement& pipe, const std::vector<pools::ProjectorElement>& projectors,
                const std::string& path) {
  if (pipe.width == 0 || pipe.height == 0) fail(path, "size " + size_of(pipe.width, pipe.height) + " has no pixels");
  if (pipe.channel_count == 0) fail(path + ".channels", "a display needs at least one channel");
  for (std::uint32_t c = 0; c < pipe.channel_count; ++c) {
    const pools::Channel& channel = pipe.channels[c];
    const std::string where = at(path + ".channels", c);
    if (channel.width == 0 || channel.height == 0) {
      fail(where + ".viewport", "size " + size_of(channel.width, channel.height) + " has no pixels");
    }
    if (std::uint64_t{channel.x} + channel.width > pipe.width || std::uint64_t{channel.y} + channel.height > pipe.height) {
      fail(where + ".viewport", size_of(channel.width, channel.height) + " at (" + std::to_string(channel.x) + ", " +
                                    std::to_string(channel.y) + ") lies outside the " +
                                    size_of(pipe.width, pipe.height) + " display");
    }
    if (channel.projector >= projectors.size()) {
      fail(where + ".projector", "no projector element " + std::to_string(channel.projector) + " (projectors has " +
                                     std::to_string(projectors.size()) + " elements)");
    }
    // A stereo eye sits half the separation off the projector's eye, which can put it
    // in the screen's plane where the mono eye is not.
    check_camera(projectors[channel.projector], channel.eye, where);
  }
}

}  // namespace

RoomConfig parse_room_config(const json& room, const std::filesystem::path& root) {
  if (!room.is_object()) fail("(room)", "must be a JSON object");
  check_fields(room, "", {"hosts", "server_host", "server_port", "server", "displays", "scene", "sync", "pipes",
                          "projectors", "tracking"});

  RoomConfig config;
  config.hosts = parse_hosts(room);
  config.server_host = room.contains("server_host")
                           ? known_host(config.hosts, string_field(room, "", "server_host"), "server_host")
                           : config.hosts.front().name;

  if (room.contains("server_port")) {
    const json& port = room.at("server_port");
    if (!port.is_number_integer() || port.get<std::int64_t>() < 1 || port.get<std::int64_t>() > 65535) {
      fail("server_port", port.dump() + " is not a port of 1..65535");
    }
    config.server_port = static_cast<std::uint16_t>(port.get<std::int64_t>());
  }
  if (room.contains("sync")) {
    config.sync = string_field(room, "", "sync");
    if (config.sync != "free" && config.sync != "locked" && config.sync != "barrier") {
      fail("sync", "'" + config.sync + "' is not free, locked or barrier");
    }
  }

  if (!room.contains("server") || !room.at("server").is_object()) fail("server", "must be aquapoold's config object");
  config.server = room.at("server");
  server::ServerConfig server;
  try {
    server = server::parse_config(config.server, protocol::kDefaultMaxMessageSize);
  } catch (const server::ConfigError& e) {
    fail("server", e.what());
  }

  config.displays = parse_displays(room, config.hosts);

  const auto& scene = string_field(room, "", "scene");
  config.scene = root / scene;
  if (!std::filesystem::is_regular_file(config.scene)) fail("scene", "no such file " + config.scene.string());

  config.projectors_json = array_field(room, "projectors");
  std::int64_t sensors = -1;  // elements of the sensor pool; -1: no such pool
  const std::string sensor_pool = room.contains("tracking") && room["tracking"].is_object()
                                      ? room["tracking"].value("pool", std::string("sensors"))
                                      : std::string("sensors");
  for (const auto& pool : server.pools) {
    if (pool.name == sensor_pool && pool.kind == protocol::PoolKind::Sensor) sensors = pool.element_count;
  }
  for (std::size_t i = 0; i < config.projectors_json.size(); ++i) {
    const std::string path = at("projectors", i);
    auto projector = parse_element(protocol::PoolKind::Projector, config.projectors_json[i], path, &pools::decode_projector);
    check_camera(projector, pools::Eye::Mono, path);
    if (projector.sensor >= 0 && projector.sensor >= sensors) {
      fail(path + ".sensor", sensors < 0 ? "the server declares no sensor pool '" + sensor_pool + "'"
                                         : "no sensor " + std::to_string(projector.sensor) + " (pool '" + sensor_pool +
                                               "' has " + std::to_string(sensors) + ")");
    }
    config.projectors.push_back(projector);
  }

  config.pipes_json = array_field(room, "pipes");
  for (std::size_t i = 0; i < config.pipes_json.size(); ++i) {
    const std::string path = at("pipes", i);
    const auto pipe = parse_element(protocol::PoolKind::Pipe, config.pipes_json[i], path, &pools::decode_pipe);
    check_pipe(pipe, config.projectors, path);
    config.pipes.push_back(pipe);
  }
  for (std::size_t i = config.pipes.size(); i < config.displays.size(); ++i) {
    fail(at("displays", i), "no pipe element " + std::to_string(i) + " (pipes has " +
                                std::to_string(config.pipes.size()) + " elements)");
  }

  const auto& pipes_pool = declared(server, "pipes", protocol::PoolKind::Pipe);
  if (pipes_pool.element_count != config.pipes.size()) {
    fail("pipes", "lists " + std::to_string(config.pipes.size()) + " elements; the server declares " +
                      std::to_string(pipes_pool.element_count) + " for pool 'pipes'");
  }
  const auto& projectors_pool = declared(server, "projectors", protocol::PoolKind::Projector);
  if (projectors_pool.element_count != config.projectors.size()) {
    fail("projectors", "lists " + std::to_string(config.projectors.size()) + " elements; the server declares " +
                           std::to_string(projectors_pool.element_count) + " for pool 'projectors'");
  }

  if (room.contains("tracking")) {
    if (!room.at("tracking").is_object()) fail("tracking", "must be an object (aquapool-tracker's walk config)");
    config.tracking = room.at("tracking");
  }
  return config;
}

LoadedRoom load_room_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw RoomConfigError(file.string() + ": cannot read");
  LoadedRoom loaded;
  try {
    loaded.written = json::parse(in);
  } catch (const json::parse_error& e) {
    throw RoomConfigError(file.string() + ": not JSON: " + e.what());
  }
  try {
    loaded.config = parse_room_config(loaded.written, std::filesystem::absolute(file).parent_path().parent_path());
  } catch (const RoomConfigError& e) {
    throw RoomConfigError(file.string() + ": " + e.what());
  }
  return loaded;
}

RoomConfig load_room_config(const std::filesystem::path& file) { return load_room_file(file).config; }

}  // namespace aquapool::room
