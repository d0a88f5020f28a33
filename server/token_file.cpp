#include "server/token_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aquapool::server {

std::string read_token_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("token file " + path.string() + " cannot be opened");
  std::stringstream content;
  content << in.rdbuf();
  std::string token = content.str();
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r')) token.pop_back();
  if (token.empty()) throw std::runtime_error("token file " + path.string() + " is empty");
  return token;
}

}  // namespace aquapool::server
