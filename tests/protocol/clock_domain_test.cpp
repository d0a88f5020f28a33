#include "protocol/clock_domain.hpp"

#include <gtest/gtest.h>

namespace aquapool::protocol {
namespace {

TEST(ClockDomainTest, ABootIdAndTimeNamespaceMakeTheDomain) {
  const auto domain = clock_domain_from("1b4e28ba-2fa1-11d2-883f-0016d3cca427", 0);
  const ClockDomain expected = {0x1b, 0x4e, 0x28, 0xba, 0x2f, 0xa1, 0x11, 0xd2,
                                0x88, 0x3f, 0x00, 0x16, 0xd3, 0xcc, 0xa4, 0x27};
  EXPECT_EQ(domain, expected);
  EXPECT_TRUE(same_clock(domain, clock_domain_from("1B4E28BA-2FA1-11D2-883F-0016D3CCA427", 0)));
}

TEST(ClockDomainTest, AnotherTimeNamespaceOrBootIsAnotherClock) {
  const char* boot = "1b4e28ba-2fa1-11d2-883f-0016d3cca427";
  EXPECT_FALSE(same_clock(clock_domain_from(boot, 4026531834), clock_domain_from(boot, 4026532001)));
  EXPECT_FALSE(same_clock(clock_domain_from(boot, 0), clock_domain_from("1b4e28ba-2fa1-11d2-883f-0016d3cca428", 0)));
}

TEST(ClockDomainTest, AMalformedBootIdIsUnknownAndMatchesNothing) {
  for (const char* bad : {"", "1b4e28ba", "1b4e28ba-2fa1-11d2-883f-0016d3cca427ff", "zz4e28ba-2fa1-11d2-883f-0016d3cca427"}) {
    SCOPED_TRACE(bad);
    const auto domain = clock_domain_from(bad, 7);
    EXPECT_EQ(domain, ClockDomain{});
    EXPECT_FALSE(same_clock(domain, domain));
  }
}

TEST(ClockDomainTest, ThisProcessIsOnItsOwnClock) {
  // Linux always has a boot id; without one every client would estimate.
  EXPECT_TRUE(same_clock(this_clock_domain(), this_clock_domain()));
}

}  // namespace
}  // namespace aquapool::protocol
