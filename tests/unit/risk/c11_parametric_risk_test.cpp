// Parametric roll risk of the C11 proxy (LC1, T_R 22.78 s) in a narrow-band head sea (JONSWAP
// Hs 8 m, Tp 13 s, gamma 7: the wave length is about Lpp) at 5.6 kn, where the encounter
// period is half the roll period: the ensemble's risk there is higher than after the advised
// change, the screening flags it and not the beam sea, and the advice picks the nearest safe
// alternative. Runs (600 s, 4 members, dt 1 s, sway and yaw radiation at the roll frequency)
// gave 95th-percentile maximum roll 14.4 deg in head seas at 5.6 kn, 9.0 deg at 1.6 kn,
// 13.3-15.8 deg 30 deg off the head sea (the radiation at one frequency per mode of before
// gave 10.6, 4.1 and 8.5-9.0 deg). The beam sea is compared by its screening only (the
// fixture's database has no beam-sea diffraction). The advice's warning roll is set to 10 deg
// here to make the head sea unsafe within a short test.
#include <gtest/gtest.h>

#include <cstdio>

#include "c11_assessed_ship.h"
#include "sas/risk/course_advice.h"
#include "sas/risk/parametric_screening.h"
#include "sas/risk/roll_ensemble.h"

namespace sas::risk {
namespace {

struct Case {
  const AssessedShip& ship;
  MeasuredSea sea;
  EnsembleSettings settings;
};

const Case& head_sea_case() {
  static const Case instance = [] {
    const AssessedShip& ship = testing::c11_lc1_assessed_ship();
    MeasuredSea sea;
    sea.hs = 8.0;
    sea.tp = 13.0;
    sea.gamma = 7.0;
    sea.direction_from = 0.0;  // the ship heads north into it
    EnsembleSettings s;
    s.horizon = 600.0;  // parametric roll needs minutes to build up from the 2 deg seed
    s.time_step = 1.0;
    s.members = 4;
    return Case{ship, sea, s};
  }();
  return instance;
}

double p95_deg(const RollRisk& r) { return rad_to_deg(r.statistics.max_roll_p95); }

TEST(C11ParametricRisk, HeadSeaIsRiskierThanTheAdvisedChangeAndTheAdviceIsNearestSafe) {
  const Case& k = head_sea_case();
  const AssessedCondition current{k.sea, {0.0, kn_to_m_s(5.6)}};
  const RollRisk now = run_ensemble(k.ship, current, k.settings);
  std::printf("head sea 5.6 kn: p95 %.2f deg, mean %.2f deg\n", p95_deg(now),
              rad_to_deg(now.statistics.expected_max_roll));

  AlternativeSettings around;
  around.heading_offsets_deg = {0.0, 30.0};
  around.speed_offsets_kn = {-4.0, 0.0};
  std::vector<AssessedAlternative> assessed;
  for (const Alternative& a : alternatives_around(k.ship, current.track, around)) {
    assessed.push_back({a, run_ensemble(k.ship, {k.sea, a.track}, k.settings)});
    std::printf("  %+.0f deg %+.0f kn: p95 %.2f deg\n", a.heading_change_deg, a.speed_change_kn,
                p95_deg(assessed.back().risk));
  }
  ASSERT_EQ(assessed.size(), 3u);  // (0, -4), (30, -4), (30, 0)

  AdviceSettings advice_settings;
  advice_settings.warning_roll = deg_to_rad(10.0);
  EXPECT_FALSE(is_safe(now, advice_settings));
  const std::optional<Advice> advice = choose_advice(assessed, now, advice_settings).advice;
  ASSERT_TRUE(advice.has_value());
  EXPECT_LT(advice->max_roll_p95, now.statistics.max_roll_p95 - deg_to_rad(3.0));
  // Nearest: no safe alternative that lowers the risk costs less than the advised one.
  for (const AssessedAlternative& a : assessed) {
    if (!is_safe(a.risk, advice_settings) || !lowers_risk(a.risk, now)) continue;
    EXPECT_GE(change_cost(a.alternative, advice_settings), advice->change_cost);
  }
  std::printf("advice: %+.0f deg %+.0f kn, p95 %.2f deg\n", advice->alternative.heading_change_deg,
              advice->alternative.speed_change_kn, rad_to_deg(advice->max_roll_p95));
}

TEST(C11ParametricRisk, ScreeningFlagsTheHeadSeaButNotTheBeamSea) {
  const Case& k = head_sea_case();
  const ScreeningWave wave = screening_wave(k.ship, k.sea);
  const ParametricScreening head =
      screen_parametric_roll(k.ship, wave, {k.sea, {0.0, kn_to_m_s(5.6)}});
  EXPECT_TRUE(head.circ1228.near_half_roll_period);
  EXPECT_TRUE(head.circ1228.parametric_roll_conditions);
  EXPECT_TRUE(head.mathieu_valid);
  EXPECT_NEAR(head.mathieu.frequency_ratio, 0.5, 0.05);
  EXPECT_TRUE(head.parametric_roll_conditions);
  const ParametricScreening beam =
      screen_parametric_roll(k.ship, wave, {k.sea, {deg_to_rad(90.0), kn_to_m_s(5.6)}});
  EXPECT_FALSE(beam.circ1228.parametric_roll_conditions);  // T_E = T_W = 13 s: 1.14 T_R/2
}

TEST(C11ParametricRisk, AlternativesStayWithinTheDatabaseSpeedRange) {
  const Case& k = head_sea_case();
  const std::vector<Alternative> all =
      alternatives_around(k.ship, {deg_to_rad(350.0), kn_to_m_s(14.0)}, AlternativeSettings{});
  // 13 headings x 5 speeds less the current track, less speeds beyond 0..16 kn (+4 kn).
  EXPECT_EQ(all.size(), 13u * 4u - 1u);
  for (const Alternative& a : all) {
    EXPECT_GE(a.track.speed, 0.0);
    EXPECT_LE(a.track.speed, kn_to_m_s(16.0) + 1e-9);
    EXPECT_GE(a.track.heading, 0.0);
    EXPECT_LT(a.track.heading, 2.0 * kPi);
  }
}

}  // namespace
}  // namespace sas::risk
