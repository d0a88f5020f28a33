#pragma once
// The server config file (--config): pools declared up front and the roles with
// their rights. docs/SERVER.md documents the schema. Loading is strict: an unknown
// field, a wrong type or a bad value throws ConfigError naming the field, e.g.
//   pools[2].kind: "projektor" is not one of projector, pipe, sensor, data

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "protocol/messages.hpp"
#include "protocol/access_rights.hpp"

namespace aquapool::server {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PoolDeclaration {
  std::string name;
  protocol::PoolKind kind = protocol::PoolKind::Data;
  std::uint32_t element_count = 0;
  std::uint32_t element_size = 0;  // resolved: never 0 after parsing
};

struct ServerConfig {
  std::string server_name = "aquapoold";
  std::vector<PoolDeclaration> pools;
  // nullopt: the config has no "roles" and the default roles apply.
  std::optional<std::map<std::string, protocol::RoleRights, std::less<>>> roles;
};

// Pool shapes are checked against max_message_size (see pool_shape.hpp).
ServerConfig parse_config(const nlohmann::json& json, std::uint32_t max_message_size);

// Reads and parses a file; errors are prefixed with the file's name.
ServerConfig load_config(const std::filesystem::path& path, std::uint32_t max_message_size);

}  // namespace aquapool::server
