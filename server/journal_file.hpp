#pragma once
// The file operations durability rests on, and nothing else: an append-only file
// with an explicit sync, whole-file reads, and a durable replace (write a temporary,
// fsync it, rename it over the old name, fsync the directory) so that a crash leaves
// either the old file or the new one, never half of either. Throw std::runtime_error
// naming the path and the system's reason.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>

#include "protocol/messages.hpp"

namespace aquapool::server {

class AppendOnlyFile {
 public:
  explicit AppendOnlyFile(const std::filesystem::path& path);
  ~AppendOnlyFile();
  AppendOnlyFile(const AppendOnlyFile&) = delete;
  AppendOnlyFile& operator=(const AppendOnlyFile&) = delete;

  // write(2) until every byte is in the kernel: it survives a crash of this process
  // (not of the machine) from then on.
  void append(std::span<const std::byte> bytes);
  // fdatasync(2): what was appended survives a power loss from then on.
  void sync();
  std::uint64_t size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

// The whole file, or nullopt when it does not exist.
std::optional<protocol::Bytes> read_whole_file(const std::filesystem::path& path);
void replace_file_durably(const std::filesystem::path& path, std::span<const std::byte> bytes);
// Cuts the file to `size` bytes and syncs it.
void truncate_file(const std::filesystem::path& path, std::uint64_t size);

}  // namespace aquapool::server
