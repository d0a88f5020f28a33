#include "agent/process_log.hpp"

#include <algorithm>
#include <stdexcept>

namespace aquapool::agent {

namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

ProcessLog::ProcessLog(std::filesystem::path dir, std::string name, std::uint64_t limit)
    : path_(dir / (name + ".log")), rotated_(dir / (name + ".log.1")), limit_(std::max<std::uint64_t>(limit, 1)) {
  std::filesystem::create_directories(dir);
  open();
  std::error_code error;
  const auto rotated = std::filesystem::file_size(rotated_, error);
  written_ = size_ + (error ? 0 : rotated);
}

void ProcessLog::open() {
  out_.close();
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error("cannot open the log " + path_.string());
  std::error_code error;
  const auto size = std::filesystem::file_size(path_, error);
  size_ = error ? 0 : size;
}

void ProcessLog::append(std::string_view bytes) {
  while (!bytes.empty()) {
    if (size_ >= limit_) {
      out_.close();
      std::filesystem::rename(path_, rotated_);
      open();
    }
    const auto room = static_cast<std::size_t>(limit_ - size_);
    const auto part = bytes.substr(0, std::min(room, bytes.size()));
    out_.write(part.data(), static_cast<std::streamsize>(part.size()));
    out_.flush();
    size_ += part.size();
    written_ += part.size();
    bytes.remove_prefix(part.size());
  }
}

std::string ProcessLog::tail(std::uint64_t bytes) const {
  std::string text = read_file(rotated_) + read_file(path_);
  if (text.size() > bytes) text.erase(0, text.size() - static_cast<std::size_t>(bytes));
  return text;
}

}  // namespace aquapool::agent
