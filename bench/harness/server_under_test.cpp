#include "bench/harness/server_under_test.hpp"

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace aquapool::bench::harness {
namespace {

std::string temporary_port_file() {
  static int counter = 0;
  return "/tmp/aquapool-bench-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + ".port";
}

ChildSpec server_child(const ServerSpec& spec, const std::string& port_file) {
  ChildSpec child;
  child.program = executable_dir() + "/aquapoold";
  child.args = {"--listen", spec.listen, "--port", "0", "--port-file", port_file, "--log-level", "warn"};
  child.args.insert(child.args.end(), spec.extra_args.begin(), spec.extra_args.end());
  child.netns = spec.netns;
  child.log_file = spec.log_file;
  return child;
}

}  // namespace

ServerUnderTest::ServerUnderTest(const ServerSpec& spec)
    : port_file_(temporary_port_file()), process_(server_child(spec, port_file_)) {
  port_ = wait_for_port_file(port_file_, std::chrono::seconds(10));
}

ServerUnderTest::~ServerUnderTest() {
  process_.stop();
  std::remove(port_file_.c_str());
}

double ServerUnderTest::cpu_seconds() const {
  std::ifstream in("/proc/" + std::to_string(process_.pid()) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields after the parenthesised command name; utime and stime are fields 14, 15.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace aquapool::bench::harness
