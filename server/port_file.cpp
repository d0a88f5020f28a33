#include "server/port_file.hpp"

#include <fstream>
#include <stdexcept>

namespace aquapool::server {

void write_port_file(const std::filesystem::path& path, std::uint16_t port) {
  const auto temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << port << '\n';
    if (!out.flush()) throw std::runtime_error("cannot write port file " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace aquapool::server
