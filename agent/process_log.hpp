#pragma once
// A process's output as the agent keeps it: appended to <dir>/<name>.log, which is
// rotated to <name>.log.1 (replacing the older one) once it would exceed `limit` bytes,
// so a process that writes without end costs at most twice `limit` of disk.
// No threads; the agent's I/O thread writes and reads.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace aquapool::agent {

class ProcessLog {
 public:
  // Throws std::runtime_error naming the file if it cannot be opened.
  ProcessLog(std::filesystem::path dir, std::string name, std::uint64_t limit);

  void append(std::string_view bytes);
  // The newest `bytes` of output at most, across the rotation.
  std::string tail(std::uint64_t bytes) const;
  // How many bytes were ever written (those kept when the agent started included):
  // a follower asks for what came after the count it saw last.
  std::uint64_t written() const { return written_; }

  const std::filesystem::path& path() const { return path_; }

 private:
  void open();

  std::filesystem::path path_, rotated_;
  std::uint64_t limit_;
  std::uint64_t size_ = 0;
  std::uint64_t written_ = 0;
  std::ofstream out_;
};

}  // namespace aquapool::agent
