#pragma once
// --port-file: a process that listened on port 0 tells its starter which port it got
// (aquapoold, aquapool-console). Written to a temporary name and renamed, so a reader
// never sees a partial number.

#include <cstdint>
#include <filesystem>

namespace aquapool::server {

// Throws std::runtime_error naming the file when it cannot be written.
void write_port_file(const std::filesystem::path& path, std::uint16_t port);

}  // namespace aquapool::server
