// Alert commands bound to their senders (issue 25 item 1): which participant may claim which
// source, by participant name or, under DDS Security, by certificate common name (the
// configuration's stations: service_config_test.cpp).
#include "sas/roll_advisor/alert_stations.h"

#include <gtest/gtest.h>

namespace sas::roll_advisor {
namespace {

const std::vector<AlertStation> kStations{{"sas_bridge", {"bridge-sas"}},
                                          {"bridge_display", {"bridge-*"}}};

TEST(AlertStations, WithoutStationsEverySenderMayClaimAnySource) {
  EXPECT_EQ(station_refusal({}, false, {}, "bridge-evil"), "");
}

TEST(AlertStations, AStationMayClaimOnlyItsOwnSources) {
  EXPECT_EQ(station_refusal(kStations, false, {"sas_bridge", ""}, "bridge-sas"), "");
  EXPECT_EQ(station_refusal(kStations, false, {"sas_bridge", ""}, "bridge-evil"),
            "alert command from participant \"sas_bridge\" refused: it may not claim source "
            "\"bridge-evil\" (its sources: bridge-sas)");
  EXPECT_EQ(station_refusal(kStations, false, {"bridge_display", ""}, "bridge-2"), "");
  EXPECT_NE(station_refusal(kStations, false, {"bridge_display", ""}, "cam-1"), "");
  EXPECT_NE(station_refusal(kStations, false, {"bridge_display", ""}, "bridge"), "")
      << "the prefix is \"bridge-\"";
}

TEST(AlertStations, ASenderThatIsNoStationOrUnknownIsRefused) {
  EXPECT_EQ(station_refusal(kStations, false, {"test_peer", ""}, "bridge-sas"),
            "alert command from participant \"test_peer\" refused: not an alert station of the "
            "configuration");
  EXPECT_EQ(station_refusal(kStations, false, {}, "bridge-sas"),
            "alert command claiming source \"bridge-sas\" refused: its sender's participant name "
            "is unknown (not discovered)");
}

TEST(AlertStations, UnderSecurityTheCertificateNotTheAnnouncedNameCounts) {
  // A neighbour announcing the bridge's participant name with a gateway's certificate.
  EXPECT_EQ(station_refusal(kStations, true, {"sas_bridge", "nav_gateway"}, "bridge-sas"),
            "alert command from certificate \"nav_gateway\" refused: not an alert station of the "
            "configuration");
  EXPECT_EQ(station_refusal(kStations, true, {"anything", "bridge_display"}, "bridge-web"), "");
  EXPECT_NE(station_refusal(kStations, true, {"bridge_display", ""}, "bridge-web"), "");
}

TEST(AlertStations, TheCommonNameIsReadFromEitherSubjectOrder) {
  EXPECT_EQ(common_name_of("CN=bridge_display,O=ShipAtSea,C=NO"), "bridge_display");
  EXPECT_EQ(common_name_of("C=NO, O=ShipAtSea, CN=bridge_display"), "bridge_display");
  EXPECT_EQ(common_name_of("/C=NO/O=ShipAtSea/CN=nav_gateway"), "nav_gateway");
  EXPECT_EQ(common_name_of("O=ShipAtSea,C=NO"), "");
}

}  // namespace
}  // namespace sas::roll_advisor
