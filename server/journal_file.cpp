#include "server/journal_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace aquapool::server {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(errno));
}

class Fd {
 public:
  Fd(const std::filesystem::path& path, int flags) : fd_(::open(path.c_str(), flags | O_CLOEXEC, 0644)) {
    if (fd_ < 0) fail("cannot open", path);
  }
  ~Fd() { ::close(fd_); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

void write_all(int fd, std::span<const std::byte> bytes, const std::filesystem::path& path) {
  while (!bytes.empty()) {
    const ssize_t written = ::write(fd, bytes.data(), bytes.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", path);
    }
    bytes = bytes.subspan(static_cast<std::size_t>(written));
  }
}

void sync_directory_of(const std::filesystem::path& path) {
  const auto directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  Fd dir(directory, O_RDONLY | O_DIRECTORY);
  if (::fsync(dir.get()) != 0) fail("cannot fsync directory", directory);
}

}  // namespace

AppendOnlyFile::AppendOnlyFile(const std::filesystem::path& path)
    : path_(path), fd_(::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0) fail("cannot open", path);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    ::close(fd_);
    fail("cannot stat", path);
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

AppendOnlyFile::~AppendOnlyFile() { ::close(fd_); }

void AppendOnlyFile::append(std::span<const std::byte> bytes) {
  write_all(fd_, bytes, path_);
  size_ += bytes.size();
}

void AppendOnlyFile::sync() {
  if (::fdatasync(fd_) != 0) fail("cannot fdatasync", path_);
}

std::optional<protocol::Bytes> read_whole_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return std::nullopt;
    fail("cannot open", path);
  }
  protocol::Bytes bytes;
  std::byte chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("cannot read", path);
    }
    if (n == 0) break;
    bytes.insert(bytes.end(), chunk, chunk + n);
  }
  ::close(fd);
  return bytes;
}

void replace_file_durably(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  const auto temporary = std::filesystem::path(path.string() + ".tmp");
  {
    Fd out(temporary, O_WRONLY | O_CREAT | O_TRUNC);
    write_all(out.get(), bytes, temporary);
    if (::fsync(out.get()) != 0) fail("cannot fsync", temporary);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot rename " + temporary.string() + " to", path);
  sync_directory_of(path);
}

void truncate_file(const std::filesystem::path& path, std::uint64_t size) {
  Fd file(path, O_WRONLY);
  if (::ftruncate(file.get(), static_cast<off_t>(size)) != 0) fail("cannot truncate", path);
  if (::fsync(file.get()) != 0) fail("cannot fsync", path);
}

}  // namespace aquapool::server
