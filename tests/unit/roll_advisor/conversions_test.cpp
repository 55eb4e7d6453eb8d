// The DDS edge of the roll advisor: valid samples become SI plain structs, invalid ones are
// rejected with a reason that names the topic, the field and the value; outputs survive the
// trip to DDS and back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "roll_advisor_fakes.h"
#include "sas/core/check.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/conversions.h"

namespace {

using namespace sas::roll_advisor;
using sas::roll_advisor::test::kTestEpoch;
using sas::roll_advisor::test::loading_sample;
using sas::roll_advisor::test::nav_sample;
using sas::roll_advisor::test::spectrum_sample;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(RollAdvisorConversions, NavBecomesRadiansAndMetresPerSecond) {
  const Converted<NavState> nav = from_dds(nav_sample(kTestEpoch, 90.0, 10.0));
  ASSERT_TRUE(nav) << nav.rejection;
  EXPECT_NEAR(nav.value->heading_rad, sas::kPi / 2.0, 1e-12);
  EXPECT_NEAR(nav.value->speed_through_water_m_s, 10.0 * 1852.0 / 3600.0, 1e-12);
  EXPECT_TRUE(std::isnan(nav.value->speed_over_ground_m_s));
  EXPECT_NEAR(nav.value->speed_m_s(), nav.value->speed_through_water_m_s, 0.0);
  EXPECT_EQ(nav.value->stamp_ns, kTestEpoch);
  // 360 deg is north.
  EXPECT_NEAR(from_dds(nav_sample(kTestEpoch, 360.0, 1.0)).value->heading_rad, 0.0, 1e-12);
}

TEST(RollAdvisorConversions, NavRejectsNanHeadingNegativeSpeedAndMissingSpeed) {
  Converted<NavState> nav = from_dds(nav_sample(kTestEpoch, kNaN, 10.0));
  ASSERT_FALSE(nav);
  EXPECT_EQ(nav.rejection, "rt/nav/state: heading_deg must be in [0, 360] deg, got nan");

  nav = from_dds(nav_sample(kTestEpoch, 361.0, 10.0));
  EXPECT_EQ(nav.rejection, "rt/nav/state: heading_deg must be in [0, 360] deg, got 361");

  nav = from_dds(nav_sample(kTestEpoch, 10.0, -3.0));
  EXPECT_EQ(nav.rejection, "rt/nav/state: speed_through_water_kn must be in [0, 40] kn, got -3");

  sas::dds::NavStateV1 sample = nav_sample(kTestEpoch, 10.0, 5.0);
  sample.speed_through_water_valid(false);
  nav = from_dds(sample);
  EXPECT_NE(nav.rejection.find("no valid speed"), std::string::npos) << nav.rejection;

  sample = nav_sample(kTestEpoch, 10.0, 5.0);
  sample.heading_valid(false);
  EXPECT_NE(from_dds(sample).rejection.find("heading_valid is false"), std::string::npos);

  sample = nav_sample(0, 10.0, 5.0);
  EXPECT_NE(from_dds(sample).rejection.find("stamp_utc_ns must be > 0"), std::string::npos);
}

TEST(RollAdvisorConversions, SpectrumKeepsPartitionsAndFillsDefaults) {
  const Converted<WaveSpectrum> spectrum = from_dds(spectrum_sample(kTestEpoch, 6.0, 11.0));
  ASSERT_TRUE(spectrum) << spectrum.rejection;
  ASSERT_EQ(spectrum.value->partitions.size(), 1U);
  const WavePartition& swell = spectrum.value->partitions[0];
  EXPECT_EQ(swell.kind, WavePartitionKind::kSwell);
  EXPECT_DOUBLE_EQ(swell.hs_m, 6.0);
  EXPECT_DOUBLE_EQ(swell.spreading_exponent, 0.0);  // NaN: long-crested
  EXPECT_DOUBLE_EQ(swell.jonswap_gamma, 3.3);       // NaN: the JONSWAP default
  EXPECT_EQ(spectrum.value->source, WaveSource::kRadar);
  EXPECT_DOUBLE_EQ(spectrum.value->total_hs_m(), 6.0);
}

TEST(RollAdvisorConversions, SpectrumWithoutEnergyOrWithBadFieldsIsRejected) {
  Converted<WaveSpectrum> spectrum = from_dds(spectrum_sample(kTestEpoch, 0.0));
  ASSERT_FALSE(spectrum);
  EXPECT_NE(spectrum.rejection.find("rt/env/wave_spectrum: no energy"), std::string::npos)
      << spectrum.rejection;

  sas::dds::WaveSpectrumV1 sample = spectrum_sample(kTestEpoch, 3.0);
  sample.partitions().clear();
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/env/wave_spectrum: no energy: no partitions and no binned spectrum");

  sample = spectrum_sample(kTestEpoch, 3.0);
  sample.partitions()[0].tp_s(kNaN);
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/env/wave_spectrum: partitions[0].tp_s must be in [2, 30] s, got nan");

  sample = spectrum_sample(kTestEpoch, 3.0);
  sample.source(sas::dds::WAVE_SOURCE_UNKNOWN);
  EXPECT_NE(from_dds(sample).rejection.find("source must be radar"), std::string::npos);

  // A binned spectrum whose density does not fill the grid.
  sample = spectrum_sample(kTestEpoch, 3.0);
  sample.binned_valid(true);
  sample.binned().frequencies_rad_s({0.4, 0.5});
  sample.binned().directions_from_deg({0.0});
  sample.binned().density_m2_s_rad2({1.0});
  EXPECT_NE(from_dds(sample).rejection.find("binned.density_m2_s_rad2 must hold 2 x 1"),
            std::string::npos);

  // Issue 25 (2): a binned spectrum alone carries energy when one density is > 0, but the
  // ensemble cannot assess it (it realises the dominant parametric partition): refused, so
  // that it does not replace the last assessable sea state.
  sample.partitions().clear();
  sample.spectrum_type(sas::dds::SPECTRUM_TYPE_BINNED);
  sample.binned().density_m2_s_rad2({0.0, 2.0});
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/env/wave_spectrum: no parametric partition with energy (hs_m > 0): a spectrum of "
            "bins alone is not assessed, so the last assessable sea state is kept");
  // With a parametric partition beside the bins it is taken, bins and all.
  sample.partitions().push_back(spectrum_sample(kTestEpoch, 3.0).partitions()[0]);
  const Converted<WaveSpectrum> both = from_dds(sample);
  ASSERT_TRUE(both) << both.rejection;
  EXPECT_EQ(both.value->binned->density_m2_s_rad2.size(), 2U);
}

// Issue 25: what the IDL bounds (4 partitions, 128 x 72 bins, 9216 densities) and what no sea
// can be (Hs 30 m at Tp 2 s: Hs / L_p = 30 / 6.24 = 4.8, where waves break at 1/7) are refused
// with the field and the numbers; the steepest seas measured (1/15 at Tp 8 s) pass.
TEST(RollAdvisorConversions, SpectrumBeyondTheIdlBoundsOrSteeperThanBreakingIsRejected) {
  sas::dds::WaveSpectrumV1 sample = spectrum_sample(kTestEpoch, 3.0);
  for (int i = 0; i < 4; ++i) sample.partitions().push_back(sample.partitions()[0]);
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/env/wave_spectrum: partitions holds 5 elements, more than the IDL's bound of 4");

  sample = spectrum_sample(kTestEpoch, 3.0);
  sample.binned_valid(true);
  sample.binned().frequencies_rad_s(std::vector<double>(129, 0.5));
  sample.binned().directions_from_deg({0.0});
  sample.binned().density_m2_s_rad2(std::vector<double>(1'000'000, 1.0));
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/env/wave_spectrum: binned.frequencies_rad_s holds 129 elements, more than the "
            "IDL's bound of 128");

  sample = spectrum_sample(kTestEpoch, 30.0, 2.0);
  const std::string steep = from_dds(sample).rejection;
  EXPECT_NE(steep.find("partitions[0].hs_m 30 m at tp_s 2 s is steeper than breaking waves: "
                       "Hs / L_p = 4.80"),
            std::string::npos)
      << steep;
  // Hs / L_p = 1/15 at Tp 8 s (L_p = 99.9 m, Hs 6.66 m): steep but real.
  EXPECT_TRUE(from_dds(spectrum_sample(kTestEpoch, 6.66, 8.0)));
}

TEST(RollAdvisorConversions, LoadingNeedsGmOrKgAndPositiveDraughts) {
  ASSERT_TRUE(from_dds(loading_sample(kTestEpoch)));
  sas::dds::LoadingConditionV1 sample = loading_sample(kTestEpoch);
  sample.gm_m(kNaN);
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/ship/loading: gm_m and kg_m are both NaN: one of them is needed");
  sample = loading_sample(kTestEpoch);
  sample.draught_aft_m(-1.0);
  EXPECT_EQ(from_dds(sample).rejection,
            "rt/ship/loading: draught_aft_m must be in [0.01, 30] m, got -1");
  sample = loading_sample(kTestEpoch);
  sample.name("");
  EXPECT_EQ(from_dds(sample).rejection, "rt/ship/loading: name must not be empty");
}

TEST(RollAdvisorConversions, AlertCommandNeedsAnId) {
  sas::dds::AlertCommandV1 sample;
  sample.stamp_utc_ns(static_cast<unsigned long long>(kTestEpoch));
  sample.command(sas::dds::ALERT_COMMAND_ACKNOWLEDGE);
  sample.id(0);
  EXPECT_EQ(from_dds(sample).rejection, "rt/bam/alert_commands: id must be in [1, 9999999], got 0");
  sample.id(3100);
  const Converted<AlertCommand> command = from_dds(sample);
  ASSERT_TRUE(command);
  EXPECT_EQ(command.value->type, AlertCommandType::kAcknowledge);
}

TEST(RollAdvisorConversions, InputsRoundTripThroughDds) {
  const NavState nav = *from_dds(nav_sample(kTestEpoch, 271.5, 7.5)).value;
  const NavState nav_back = *from_dds(to_dds(nav)).value;
  EXPECT_NEAR(nav_back.heading_rad, nav.heading_rad, 1e-12);
  EXPECT_NEAR(nav_back.speed_through_water_m_s, nav.speed_through_water_m_s, 1e-12);

  const WaveSpectrum spectrum = *from_dds(spectrum_sample(kTestEpoch, 4.0)).value;
  const WaveSpectrum spectrum_back = *from_dds(to_dds(spectrum)).value;
  EXPECT_DOUBLE_EQ(spectrum_back.partitions[0].tp_s, spectrum.partitions[0].tp_s);
  EXPECT_EQ(spectrum_back.window_start_ns, spectrum.window_start_ns);

  const LoadingCondition loading = *from_dds(loading_sample(kTestEpoch)).value;
  EXPECT_TRUE(from_dds(to_dds(loading)).value->same_condition(loading));
}

TEST(RollAdvisorConversions, OutputsRoundTripThroughDds) {
  RollRisk risk;
  risk.stamp_ns = kTestEpoch;
  risk.evaluation_id = 5;
  risk.condition.heading_rad = 1.0;
  risk.condition.loading_name = "LC1";
  risk.p95_max_roll_rad = 0.4;
  risk.exceedance = {{0.3, 0.2}, {0.5, 0.01}};
  risk.time_to_onset_s = 120.0;
  risk.screening = Screening::kSusceptible;
  risk.recommendation = Recommendation{2.0, 5.0, 0.1};
  risk.ensemble_size = 20;
  const RollRisk risk_back = risk_from_dds(to_dds(risk));
  EXPECT_EQ(risk_back.evaluation_id, 5U);
  EXPECT_NEAR(risk_back.condition.heading_rad, 1.0, 1e-12);
  EXPECT_NEAR(risk_back.p95_max_roll_rad, 0.4, 1e-12);
  ASSERT_EQ(risk_back.exceedance.size(), 2U);
  EXPECT_NEAR(risk_back.exceedance[1].threshold_rad, 0.5, 1e-12);
  EXPECT_EQ(risk_back.screening, Screening::kSusceptible);
  ASSERT_TRUE(risk_back.recommendation);
  EXPECT_NEAR(risk_back.recommendation->speed_m_s, 5.0, 1e-12);
  risk.recommendation.reset();
  EXPECT_TRUE(std::isnan(to_dds(risk).recommended_heading_deg()));

  PolarLookup polar;
  polar.speeds_m_s = {0.0, 5.0};
  polar.headings_rad = {0.0, 1.0, 2.0};
  polar.cells.assign(6, PolarCell{0.1, 0.2, false, PolarProvenance::kDatabaseAndLive, true});
  const PolarLookup polar_back = polar_from_dds(to_dds(polar));
  ASSERT_EQ(polar_back.cells.size(), 6U);
  EXPECT_EQ(polar_back.cells[3].provenance, PolarProvenance::kDatabaseAndLive);
  EXPECT_TRUE(polar_back.cells[3].live_disagrees);
  EXPECT_NEAR(polar_back.headings_rad[2], 2.0, 1e-12);
  polar.cells.pop_back();
  EXPECT_THROW(to_dds(polar), sas::InternalError);  // grid and cells disagree

  Alert alert{7,
              2,
              kTestEpoch,
              AlertPriority::kAlarm,
              AlertCategory::kA,
              AlertState::kActiveResponsibilityTransferred,
              AlertOrigin::kSystem,
              3,
              1,
              kTestEpoch,
              "SAS-PRR",
              "rt/nav/state: input stale"};
  const Alert alert_back = alert_from_dds(to_dds(alert));
  EXPECT_EQ(alert_back.state, AlertState::kActiveResponsibilityTransferred);
  EXPECT_EQ(alert_back.origin, AlertOrigin::kSystem);
  EXPECT_EQ(alert_back.text, alert.text);

  HealthReport health;
  health.service = "roll_advisor";
  health.state = ServiceState::kDegraded;
  health.inputs.push_back(InputHealth{"rt/nav/state", InputState::kStale, kTestEpoch, 6.0, 10, 2,
                                      "why", kTestEpoch, 1});
  const HealthReport health_back = health_from_dds(to_dds(health));
  EXPECT_EQ(health_back.state, ServiceState::kDegraded);
  ASSERT_EQ(health_back.inputs.size(), 1U);
  EXPECT_EQ(health_back.inputs[0].state, InputState::kStale);
  EXPECT_EQ(health_back.inputs[0].last_rejection, "why");
}

}  // namespace
