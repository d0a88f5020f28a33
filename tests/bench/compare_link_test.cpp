// The compared systems' links refuse bad addresses and unknown names with a message
// naming what was wrong, before anything is sent (the peers take --address from the
// command line).

#include <gtest/gtest.h>

#include <string>

#include "bench/compare/link.hpp"

namespace aquapool::bench::compare {
namespace {

void expect_refused(const std::string& system, const std::string& address, const std::string& named) {
  LinkOptions options{system, 400, "/tmp", std::chrono::milliseconds(500), ""};
  if (system_unavailable(system)) GTEST_SKIP() << system << ": " << *system_unavailable(system);
  try {
    connect_receiver(options, address, [](std::span<const std::byte>) {});
    ADD_FAILURE() << system << " accepted '" << address << "'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
  }
}

TEST(CompareLinkTest, MalformedAddressesAreNamed) {
  const struct {
    const char* system;
    const char* address;
  } cases[] = {
      {"aquapool-tcp", "7400"},      {"aquapool-tcp", "x:pool"}, {"aquapool-tcp", "70000:pool"},
      {"aquapool-dds", "12:"},       {"redis", "port"},          {"redis", "0"},
      {"zeromq", "tcp://10.1.2.3:5"}, {"zeromq", "ipc:///tmp/x"},
  };
  for (const auto& c : cases) expect_refused(c.system, c.address, c.address);
}

TEST(CompareLinkTest, UnknownSystemIsRefusedWithTheKnownOnes) {
  try {
    system_unavailable("mqtt");
    FAIL() << "mqtt was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("aquapool-tcp, aquapool-dds, redis, zeromq"), std::string::npos) << e.what();
  }
}

TEST(CompareLinkTest, EveryCompiledSystemSaysWhetherItRuns) {
  for (const auto& system : compare_systems()) {
    const auto why = system_unavailable(system);
    if (why) {
      EXPECT_FALSE(why->empty()) << system;
    }
  }
  EXPECT_FALSE(system_unavailable("aquapool-tcp"));
}

}  // namespace
}  // namespace aquapool::bench::compare
