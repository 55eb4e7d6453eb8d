// sas nmea-gateway on a serial line: a pseudo-terminal pair stands in for the device (the
// gateway opens the slave with termios, raw 8N1 at 38400 baud). Sentences written to the master
// (with CR LF, split across writes, a bad checksum among them) become NavStateV1 samples; the
// bad one is counted and dropped.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "nmea_gateway_harness.h"
#include "sas/dds_common/domain_id_lock.h"
#include "sas/nmea/sentence.h"

namespace {

using namespace sas::nmea;
using namespace sas::nmea::test;

void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    ASSERT_GT(n, 0);
    done += static_cast<std::size_t>(n);
  }
}

TEST(NmeaGatewaySerial, PtyLinesBecomeNavStateAndBadChecksumsAreCounted) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave = ::ptsname(master);

  sas::dds_common::DomainIdLock domain;
  GatewayProcess gateway({"--serial", slave, "--baud", "38400", "--domain",
                          std::to_string(domain.domain_id()), "--json", "--run-for-s", "60"});
  InputListener listener(domain.domain_id());
  ASSERT_TRUE(eventually([&] { return listener.matched(); }));

  write_all(master, "$HEHDT,250.0,T*00\r\n");  // bad checksum: dropped
  ASSERT_TRUE(eventually([&] {
    // One sentence cut across two writes, then a whole one.
    const std::string hdt = frame_sentence("HEHDT,045.5,T") + "\r\n";
    write_all(master, hdt.substr(0, 7));
    write_all(master, hdt.substr(7) + frame_sentence("VWVHW,045.0,T,,M,8.40,N,,K") + "\r\n");
    std::this_thread::sleep_for(100ms);
    listener.poll();
    return !listener.navs.empty() && listener.navs.back().heading_valid() &&
           listener.navs.back().speed_through_water_valid();
  }));
  const auto& nav = listener.navs.back();
  EXPECT_NEAR(nav.heading_deg(), 45.5, 1e-9);
  EXPECT_NEAR(nav.speed_through_water_kn(), 8.4, 1e-9);
  EXPECT_FALSE(nav.over_ground_valid());
  EXPECT_EQ(nav.source(), "HEHDT+VWVHW");
  for (const auto& sample : listener.navs) EXPECT_NE(sample.heading_deg(), 250.0);

  ASSERT_EQ(gateway.stop(), 0);
  const google::protobuf::Struct counters = gateway.json();
  EXPECT_EQ(number(counters, "rejected_checksum"), 1.0);
  EXPECT_EQ(number(counters, "rejected"), 1.0);
  EXPECT_GE(number(counters, "nav_published"), 1.0);
  ::close(master);
}

}  // namespace
