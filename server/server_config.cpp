#include "server/server_config.hpp"

#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "pools/elements.hpp"
#include "server/pool_shape.hpp"

namespace aquapool::server {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& message) {
  throw ConfigError(field + ": " + message);
}

void reject_unknown_fields(const json& object, const std::string& where, std::initializer_list<const char*> known) {
  for (const auto& [key, value] : object.items()) {
    bool found = false;
    std::string list;
    for (const char* k : known) {
      found = found || key == k;
      list += list.empty() ? k : std::string(", ") + k;
    }
    if (!found) fail(where.empty() ? key : where + "." + key, "unknown field (expected one of " + list + ")");
  }
}

const json& require_object(const json& value, const std::string& field) {
  if (!value.is_object()) fail(field, "expected an object, got " + value.dump());
  return value;
}

std::string read_name(const json& value, const std::string& field) {
  if (!value.is_string()) fail(field, "expected a string, got " + value.dump());
  const auto text = value.get<std::string>();
  if (text.empty() || text.size() > protocol::kMaxNameLength) {
    fail(field, value.dump() + " must be 1.." + std::to_string(protocol::kMaxNameLength) + " characters");
  }
  return text;
}

std::uint32_t read_u32(const json& value, const std::string& field) {
  if (!value.is_number_integer() || value.get<std::int64_t>() < 0 ||
      value.get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max()) {
    fail(field, "expected an integer in 0..4294967295, got " + value.dump());
  }
  return value.get<std::uint32_t>();
}

std::vector<std::string> read_patterns(const json& value, const std::string& field) {
  if (!value.is_array()) fail(field, "expected an array of pool name patterns, got " + value.dump());
  std::vector<std::string> patterns;
  for (std::size_t i = 0; i < value.size(); ++i) {
    patterns.push_back(read_name(value[i], field + "[" + std::to_string(i) + "]"));
  }
  return patterns;
}

PoolDeclaration read_pool(const json& value, const std::string& where, std::uint32_t max_message_size) {
  require_object(value, where);
  reject_unknown_fields(value, where, {"name", "kind", "element_count", "element_size"});
  for (const char* required : {"name", "kind", "element_count"}) {
    if (!value.contains(required)) fail(where + "." + required, "missing");
  }
  PoolDeclaration pool;
  pool.name = read_name(value["name"], where + ".name");
  const json& kind = value["kind"];
  const auto parsed = kind.is_string() ? pools::kind_from_name(kind.get<std::string>()) : std::nullopt;
  if (!parsed) fail(where + ".kind", kind.dump() + " is not one of projector, pipe, sensor, data");
  pool.kind = *parsed;
  pool.element_count = read_u32(value["element_count"], where + ".element_count");
  if (value.contains("element_size")) pool.element_size = read_u32(value["element_size"], where + ".element_size");

  std::optional<protocol::Error> error;
  pool.element_size = resolve_pool_shape(pool.kind, pool.element_size, pool.element_count, max_message_size, error);
  if (error) fail(where, error->message);
  return pool;
}

protocol::RoleRights read_role(const json& value, const std::string& where) {
  require_object(value, where);
  reject_unknown_fields(value, where, {"read", "write", "allocate"});
  protocol::RoleRights rights;
  if (value.contains("read")) rights.read = read_patterns(value["read"], where + ".read");
  if (value.contains("write")) rights.write = read_patterns(value["write"], where + ".write");
  if (value.contains("allocate")) {
    if (!value["allocate"].is_boolean()) fail(where + ".allocate", "expected true or false, got " + value["allocate"].dump());
    rights.allocate = value["allocate"].get<bool>();
  }
  return rights;
}

}  // namespace

ServerConfig parse_config(const json& json_config, std::uint32_t max_message_size) {
  if (!json_config.is_object()) fail("(top level)", "expected an object, got " + json_config.dump());
  reject_unknown_fields(json_config, "", {"server_name", "pools", "roles"});
  ServerConfig config;
  if (json_config.contains("server_name")) config.server_name = read_name(json_config["server_name"], "server_name");

  if (json_config.contains("pools")) {
    const json& pools = json_config["pools"];
    if (!pools.is_array()) fail("pools", "expected an array, got " + pools.dump());
    std::set<std::string, std::less<>> names;
    for (std::size_t i = 0; i < pools.size(); ++i) {
      const std::string where = "pools[" + std::to_string(i) + "]";
      auto pool = read_pool(pools[i], where, max_message_size);
      if (!names.insert(pool.name).second) fail(where + ".name", "\"" + pool.name + "\" is declared twice");
      config.pools.push_back(std::move(pool));
    }
  }

  if (json_config.contains("roles")) {
    const json& roles = require_object(json_config["roles"], "roles");
    config.roles.emplace();
    for (const auto& [name, value] : roles.items()) {
      const std::string where = "roles." + name;
      if (name.empty() || name.size() > protocol::kMaxNameLength) fail(where, "role names must be 1..128 characters");
      config.roles->emplace(name, read_role(value, where));
    }
  }
  return config;
}

ServerConfig load_config(const std::filesystem::path& path, std::uint32_t max_message_size) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path.string() + ": cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  json parsed;
  try {
    parsed = json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw ConfigError(path.string() + ": not valid JSON: " + e.what());
  }
  try {
    return parse_config(parsed, max_message_size);
  } catch (const ConfigError& e) {
    throw ConfigError(path.string() + ": " + e.what());
  }
}

}  // namespace aquapool::server
