#include "bench/compare/results.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aquapool::bench::compare {
namespace {

// First line: "<kind> <count> ignored <n> end <0|1>"; then one record per line.
struct Head {
  std::size_t count = 0;
  std::uint64_t ignored = 0;
  bool saw_end = false;
};

std::runtime_error bad_file(const std::string& path, std::size_t line, const std::string& what) {
  return std::runtime_error("compare result " + path + " line " + std::to_string(line) + ": " + what);
}

Head read_head(std::istream& in, const std::string& path, const std::string& kind) {
  std::string line, word, ignored_word, end_word;
  Head head;
  int end = 0;
  if (!std::getline(in, line)) throw bad_file(path, 1, "empty (the peer ended before writing)");
  std::istringstream fields(line);
  if (!(fields >> word >> head.count >> ignored_word >> head.ignored >> end_word >> end) || word != kind ||
      ignored_word != "ignored" || end_word != "end" || (end != 0 && end != 1)) {
    throw bad_file(path, 1, "expected '" + kind + " N ignored N end 0|1', got '" + line + "'");
  }
  head.saw_end = end == 1;
  return head;
}

template <typename Record, typename Parse>
std::vector<Record> read_records(std::istream& in, const std::string& path, std::size_t count, Parse parse) {
  std::vector<Record> records;
  records.reserve(count);
  std::string line;
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::getline(in, line)) throw bad_file(path, i + 2, "missing: the head promised " + std::to_string(count));
    std::istringstream fields(line);
    Record record;
    if (!parse(fields, record)) throw bad_file(path, i + 2, "malformed record '" + line + "'");
    records.push_back(record);
  }
  return records;
}

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write compare result " + path);
  return out;
}

}  // namespace

void write_subscriber_result(const std::string& path, const SubscriberResult& result) {
  auto out = open_for_writing(path);
  out << "deliveries " << result.measured.size() << " ignored " << result.ignored << " end " << (result.saw_end ? 1 : 0)
      << "\n";
  for (const auto& d : result.measured) out << d.sequence << " " << d.latency_ns << "\n";
}

void write_display_result(const std::string& path, const DisplayResult& result) {
  auto out = open_for_writing(path);
  out << "frames " << result.frames.size() << " ignored " << result.ignored << " end " << (result.saw_end ? 1 : 0)
      << "\n";
  for (const auto& f : result.frames) out << f.slot_ns << " " << f.present_ns << " " << f.sequence << " " << f.sent_ns << "\n";
}

SubscriberResult read_subscriber_result(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("compare result " + path + " is missing (the peer did not finish)");
  const auto head = read_head(in, path, "deliveries");
  SubscriberResult result;
  result.ignored = head.ignored;
  result.saw_end = head.saw_end;
  result.measured = read_records<Delivery>(in, path, head.count, [](std::istream& fields, Delivery& d) {
    return static_cast<bool>(fields >> d.sequence >> d.latency_ns);
  });
  return result;
}

DisplayResult read_display_result(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("compare result " + path + " is missing (the peer did not finish)");
  const auto head = read_head(in, path, "frames");
  DisplayResult result;
  result.ignored = head.ignored;
  result.saw_end = head.saw_end;
  result.frames = read_records<ShownFrame>(in, path, head.count, [](std::istream& fields, ShownFrame& f) {
    return static_cast<bool>(fields >> f.slot_ns >> f.present_ns >> f.sequence >> f.sent_ns);
  });
  return result;
}

}  // namespace aquapool::bench::compare
