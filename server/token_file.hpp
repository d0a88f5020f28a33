#pragma once
// The shared secret of --token-file: the file's content without its trailing newline.

#include <filesystem>
#include <string>

namespace aquapool::server {

// Throws std::runtime_error naming the file if it cannot be read or holds no token.
std::string read_token_file(const std::filesystem::path& path);

}  // namespace aquapool::server
