// The service's evaluator on libs/risk, on the C11 proxy (LC1, T_R 22.78 s) in the head sea of
// tests/unit/risk/c11_parametric_risk_test.cpp (JONSWAP Hs 8 m, Tp 13 s, gamma 7, 5.6 kn):
// the screening flags parametric roll, the advice (warning roll 10 deg, as there) recommends a
// change with a lower 95th-percentile roll that the screening clears (1 kn: p95 7.4 deg, clear;
// at 2 kn Circ.1228 flags it), and a stop requested before the work ends it.
#ifdef SAS_HAVE_RISK
#include "sas/roll_advisor/risk_engine_evaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "c11_assessed_ship.h"
#include "roll_advisor_fakes.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/conversions.h"

namespace {

using namespace sas::roll_advisor;

EvaluationInputs head_sea_inputs() {
  EvaluationInputs inputs;
  inputs.now_ns = test::kTestEpoch;
  inputs.nav = *from_dds(test::nav_sample(test::kTestEpoch, 0.0, 5.6)).value;
  sas::dds::WaveSpectrumV1 spectrum = test::spectrum_sample(test::kTestEpoch, 8.0, 13.0);
  spectrum.partitions()[0].jonswap_gamma(7.0);
  spectrum.partitions()[0].mean_direction_from_deg(0.0);  // head seas for heading 0
  inputs.spectrum = *from_dds(spectrum).value;
  inputs.loading = *from_dds(test::loading_sample(test::kTestEpoch)).value;
  inputs.parameters.roll_thresholds_rad = {sas::deg_to_rad(10.0), sas::deg_to_rad(25.0)};
  inputs.parameters.horizon_s = 600.0;
  inputs.parameters.ensemble_size = 4;
  // 4.6 kn slower: 1 kn, where the screening is clear too (at 2 kn Circ.1228 still flags the
  // half-period resonance, so 4 kn slower is no longer a candidate of the advice).
  inputs.parameters.alternative_speed_offsets_m_s = {sas::kn_to_m_s(-4.6)};
  inputs.parameters.worker_threads = 2;
  return inputs;
}

const sas::risk::AssessedShip& c11_lc1() { return sas::testing::c11_lc1_assessed_ship(); }

RiskEngineSettings head_sea_settings() {
  RiskEngineSettings settings;
  settings.ensemble.time_step = 1.0;
  settings.advice.warning_roll = sas::deg_to_rad(10.0);
  return settings;
}

TEST(RiskEngineEvaluator, HeadSeaIsFlaggedAndAChangeIsRecommended) {
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", head_sea_settings());
  const std::optional<EvaluationResult> result = evaluator.evaluate(head_sea_inputs(), {});
  ASSERT_TRUE(result);
  const RollRisk& risk = result->risk;
  std::printf("head sea 5.6 kn: p95 %.2f deg, mean %.2f deg\n",
              sas::rad_to_deg(risk.p95_max_roll_rad), sas::rad_to_deg(risk.expected_max_roll_rad));
  EXPECT_EQ(risk.ensemble_size, 4U);
  EXPECT_EQ(risk.alternatives_evaluated, 1U);  // 4.6 kn slower
  ASSERT_EQ(risk.exceedance.size(), 2U);
  EXPECT_EQ(risk.screening, Screening::kSusceptible);
  EXPECT_NEAR(risk.condition.relative_wave_heading_rad, sas::kPi, 1e-9);
  EXPECT_NEAR(risk.condition.natural_roll_period_s, 22.78, 0.5);
  ASSERT_TRUE(risk.recommendation) << "p95 " << sas::rad_to_deg(risk.p95_max_roll_rad);
  EXPECT_LT(risk.recommendation->p95_max_roll_rad, risk.p95_max_roll_rad);
  EXPECT_NEAR(sas::m_s_to_kn(risk.recommendation->speed_m_s), 1.0, 1e-9);
  ASSERT_EQ(result->live.size(), 2U);  // the current track and the alternative, for the polar
  EXPECT_TRUE(result->live[0].current);
  EXPECT_DOUBLE_EQ(result->live[0].p95_max_roll_rad, risk.p95_max_roll_rad);
  std::printf("advice: heading %.0f deg, %.1f kn, p95 %.2f deg\n",
              sas::rad_to_deg(risk.recommendation->heading_rad),
              sas::m_s_to_kn(risk.recommendation->speed_m_s),
              sas::rad_to_deg(risk.recommendation->p95_max_roll_rad));
}

// Issue 21: the current condition's risk is handed on once, before the alternatives are done:
// the same ensemble figures as the complete risk, no advice and no alternatives yet.
TEST(RiskEngineEvaluator, TheCurrentRiskComesFirstThenTheCompleteOne) {
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", head_sea_settings());
  std::vector<RollRisk> current;
  evaluator.set_current_risk_callback([&](const RollRisk& risk) { current.push_back(risk); });
  const std::optional<EvaluationResult> result = evaluator.evaluate(head_sea_inputs(), {});
  ASSERT_TRUE(result);
  ASSERT_EQ(current.size(), 1U);
  const RollRisk& first = current.front();
  EXPECT_EQ(first.alternatives_evaluated, 0U);
  EXPECT_FALSE(first.recommendation.has_value());
  EXPECT_EQ(first.advice, AdviceStatus::kPending);
  EXPECT_EQ(first.ensemble_size, 4U);
  EXPECT_DOUBLE_EQ(first.p95_max_roll_rad, result->risk.p95_max_roll_rad);
  EXPECT_DOUBLE_EQ(first.expected_max_roll_rad, result->risk.expected_max_roll_rad);
  EXPECT_EQ(first.screening, result->risk.screening);
  EXPECT_EQ(result->risk.alternatives_evaluated, 1U);
  EXPECT_TRUE(result->risk.recommendation.has_value());
  // Without alternatives there is nothing to wait for: the complete risk alone.
  EvaluationInputs alone = head_sea_inputs();
  alone.parameters.alternative_speed_offsets_m_s.clear();
  alone.parameters.alternative_heading_offsets_rad.clear();
  current.clear();
  ASSERT_TRUE(evaluator.evaluate(alone, {}));
  EXPECT_TRUE(current.empty());
  // A stopped evaluation hands nothing on.
  std::stop_source stopped;
  stopped.request_stop();
  EXPECT_FALSE(evaluator.evaluate(head_sea_inputs(), stopped.get_token()));
  EXPECT_TRUE(current.empty());
}

// Issue 21: the alternatives are handed on as they finish, between the current risk and the
// complete one: each partial risk has more of them than the one before (never all: the
// complete risk follows), says how many of how many, keeps the advice pending, and lists
// exactly the figures the complete risk then gives those tracks (the same members).
TEST(RiskEngineEvaluator, AlternativesArePublishedProgressivelyAsTheyFinish) {
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", head_sea_settings());
  EvaluationInputs inputs = head_sea_inputs();
  inputs.parameters.ensemble_size = 2;
  inputs.parameters.horizon_s = 120.0;
  inputs.parameters.alternative_heading_offsets_rad = {sas::deg_to_rad(-60.0),
                                                       sas::deg_to_rad(60.0)};
  inputs.parameters.alternative_speed_offsets_m_s = {sas::kn_to_m_s(-4.6)};
  inputs.parameters.live_alternatives = 0;  // every cleared track
  std::vector<RollRisk> current, partial;
  evaluator.set_current_risk_callback([&](const RollRisk& risk) { current.push_back(risk); });
  evaluator.set_partial_risk_callback([&](const RollRisk& risk) { partial.push_back(risk); });
  const std::optional<EvaluationResult> result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result);
  const RollRisk& complete = result->risk;
  const unsigned planned = complete.alternatives_planned;
  std::printf("%u alternatives, %zu partial stages\n", planned, partial.size());
  ASSERT_GE(planned, 3U);
  EXPECT_EQ(complete.stage, RiskStage::kComplete);
  EXPECT_EQ(complete.alternatives_evaluated, planned);
  ASSERT_EQ(complete.alternatives.size(), planned);
  ASSERT_EQ(current.size(), 1U);
  EXPECT_EQ(current[0].stage, RiskStage::kCurrentCondition);
  EXPECT_EQ(current[0].alternatives_planned, planned);
  EXPECT_TRUE(current[0].alternatives.empty());
  ASSERT_FALSE(partial.empty());
  unsigned before = 0;
  for (const RollRisk& p : partial) {
    EXPECT_EQ(p.stage, RiskStage::kAlternativesPartial);
    EXPECT_EQ(p.advice, AdviceStatus::kPending);
    EXPECT_FALSE(p.recommendation.has_value());
    EXPECT_EQ(p.alternatives_planned, planned);
    EXPECT_GT(p.alternatives_evaluated, before);
    EXPECT_LT(p.alternatives_evaluated, planned);
    ASSERT_EQ(p.alternatives.size(), p.alternatives_evaluated);
    EXPECT_DOUBLE_EQ(p.p95_max_roll_rad, complete.p95_max_roll_rad);
    for (const AlternativeRisk& a : p.alternatives) {
      const auto same =
          std::find_if(complete.alternatives.begin(), complete.alternatives.end(),
                       [&](const AlternativeRisk& c) {
                         return c.heading_rad == a.heading_rad && c.speed_m_s == a.speed_m_s;
                       });
      ASSERT_NE(same, complete.alternatives.end());
      EXPECT_DOUBLE_EQ(a.p95_max_roll_rad, same->p95_max_roll_rad);
      EXPECT_EQ(a.exceedance_probability, same->exceedance_probability);
    }
    before = p.alternatives_evaluated;
  }
  // A stopped evaluation hands nothing on.
  partial.clear();
  std::stop_source stopped;
  stopped.request_stop();
  EXPECT_FALSE(evaluator.evaluate(inputs, stopped.get_token()));
  EXPECT_TRUE(partial.empty());
}

// Issue 21: a +-90 deg fan with speed changes, thinned to live ensembles for the tracks the
// screening clears (the only ones the advice may recommend), the nearest first: the live
// alternatives are exactly the `live_alternatives` cheapest cleared tracks, and 0 keeps every
// cleared one.
TEST(RiskEngineEvaluator, LiveEnsemblesOnlyForTheNearestTracksTheScreeningClears) {
  RiskEngineSettings settings = head_sea_settings();
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", settings);
  EvaluationInputs inputs = head_sea_inputs();
  inputs.parameters.ensemble_size = 1;
  inputs.parameters.horizon_s = 120.0;
  inputs.parameters.alternative_heading_offsets_rad.clear();
  for (double d = -90.0; d <= 90.0; d += 15.0)
    if (d != 0.0) inputs.parameters.alternative_heading_offsets_rad.push_back(sas::deg_to_rad(d));
  inputs.parameters.alternative_speed_offsets_m_s = {sas::kn_to_m_s(-4.6), sas::kn_to_m_s(4.0)};

  // The cleared tracks and their costs, from the screening and the advice's cost directly.
  const sas::risk::AssessedShip& ship = c11_lc1();
  const sas::risk::MeasuredSea sea = [&] {
    sas::risk::MeasuredSea m;
    m.hs = 8.0;
    m.tp = 13.0;
    m.gamma = 7.0;
    return m;
  }();
  const sas::risk::ShipTrackOverWater track{0.0, sas::kn_to_m_s(5.6)};
  sas::risk::AlternativeSettings around;
  around.heading_offsets_deg = {0.0};
  for (double r : inputs.parameters.alternative_heading_offsets_rad)
    around.heading_offsets_deg.push_back(sas::rad_to_deg(r));
  around.speed_offsets_kn = {0.0, -4.6, 4.0};
  const sas::risk::ScreeningWave wave = sas::risk::screening_wave(ship, sea);
  std::vector<double> cleared_costs;
  std::size_t flagged = 0;
  for (const sas::risk::Alternative& a : sas::risk::alternatives_around(ship, track, around)) {
    if (sas::risk::screen_parametric_roll(ship, wave, {sea, a.track},
                                          settings.ensemble.damping_amplitude)
            .parametric_roll_conditions) {
      ++flagged;
      continue;
    }
    cleared_costs.push_back(sas::risk::change_cost(a, settings.advice));
  }
  std::sort(cleared_costs.begin(), cleared_costs.end());
  std::printf("%zu cleared, %zu flagged by the screening\n", cleared_costs.size(), flagged);
  ASSERT_GT(cleared_costs.size(), 3U);
  ASSERT_GT(flagged, 0U);

  inputs.parameters.live_alternatives = 3;
  std::optional<EvaluationResult> result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result);
  EXPECT_EQ(result->risk.alternatives_evaluated, 3U);
  ASSERT_EQ(result->live.size(), 4U);
  std::vector<double> live_costs;
  for (std::size_t i = 1; i < result->live.size(); ++i) {
    const LiveTrack& t = result->live[i];
    EXPECT_FALSE(sas::risk::screen_parametric_roll(ship, wave, {sea, {t.heading_rad, t.speed_m_s}},
                                                   settings.ensemble.damping_amplitude)
                     .parametric_roll_conditions);
    sas::risk::Alternative a;
    a.track = {t.heading_rad, t.speed_m_s};
    a.heading_change_deg = sas::rad_to_deg(std::remainder(t.heading_rad, 2.0 * sas::kPi));
    a.speed_change_kn = sas::m_s_to_kn(t.speed_m_s) - 5.6;
    live_costs.push_back(sas::risk::change_cost(a, settings.advice));
  }
  std::sort(live_costs.begin(), live_costs.end());
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(live_costs[i], cleared_costs[i], 1e-9);

  inputs.parameters.live_alternatives = 0;
  result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result);
  EXPECT_EQ(result->risk.alternatives_evaluated, cleared_costs.size());
}

// Issue 25 (2): a speed the navigation may report but the database does not reach (20 kn
// against the fixture's 0-16 kn) is assessed at 16 kn with a caution in the evaluator's
// status (health: degraded), not a failed evaluation; back in range the caution goes.
TEST(RiskEngineEvaluator, ASpeedAboveTheDatabaseIsAssessedAtItsTopSpeedWithACaution) {
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", head_sea_settings());
  EvaluationInputs inputs = head_sea_inputs();
  inputs.parameters.ensemble_size = 1;
  inputs.parameters.horizon_s = 120.0;
  inputs.parameters.alternative_speed_offsets_m_s.clear();
  inputs.nav = *from_dds(test::nav_sample(test::kTestEpoch, 0.0, 20.0)).value;
  std::optional<EvaluationResult> result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result);
  EXPECT_NEAR(sas::m_s_to_kn(result->risk.condition.speed_m_s), 16.0, 1e-9);
  EXPECT_EQ(evaluator.status().reason,
            "speed 20.0 kn outside the database's 0.0-16.0 kn: assessed at 16.0 kn");
  EXPECT_TRUE(evaluator.status().ready);
  inputs.nav = *from_dds(test::nav_sample(test::kTestEpoch, 0.0, 12.0)).value;
  result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result);
  EXPECT_NEAR(sas::m_s_to_kn(result->risk.condition.speed_m_s), 12.0, 1e-9);
  EXPECT_EQ(evaluator.status().reason, "");
}

TEST(RiskEngineEvaluator, AScreeningFindingAloneStillGetsAdvice) {
  // The ensemble calls the track safe (p95 below a 30 deg warning roll) but the screening flags
  // it, and the roll alert policy warns on the screening: the bridge must still be told which
  // track clears it (1 kn, as above), not "no safe course nearby".
  RiskEngineSettings settings = head_sea_settings();
  settings.advice.warning_roll = sas::deg_to_rad(30.0);
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", settings);
  const std::optional<EvaluationResult> result = evaluator.evaluate(head_sea_inputs(), {});
  ASSERT_TRUE(result);
  const RollRisk& risk = result->risk;
  ASSERT_LT(risk.p95_max_roll_rad, settings.advice.warning_roll);
  EXPECT_EQ(risk.screening, Screening::kSusceptible);
  ASSERT_TRUE(risk.recommendation);
  EXPECT_NEAR(sas::m_s_to_kn(risk.recommendation->speed_m_s), 1.0, 1e-9);
}

TEST(RiskEngineEvaluator, StopRequestedGivesNoResult) {
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", head_sea_settings());
  std::stop_source stop;
  stop.request_stop();
  EXPECT_FALSE(evaluator.evaluate(head_sea_inputs(), stop.get_token()));
}

}  // namespace
#endif  // SAS_HAVE_RISK

namespace {

using namespace sas::roll_advisor;

// Issue 24: with a fresh attitude the ensemble starts from the measured roll, and the risk says
// so; a ship measured at 8 deg in this parametric sea reaches the 10 deg onset sooner than the
// 2 deg seed does (libs/risk's MeasuredRollStart shows the same on the ensemble alone).
TEST(RiskEngineEvaluator, MembersStartFromTheMeasuredRoll) {
  RiskEngineEvaluator evaluator(c11_lc1(), "LC1", head_sea_settings());
  EvaluationInputs seeded = head_sea_inputs();
  seeded.parameters.alternative_speed_offsets_m_s.clear();
  EvaluationInputs measured = seeded;
  measured.measured_roll = MeasuredRollState{test::kTestEpoch, sas::deg_to_rad(8.0), 0.0,
                                             sas::deg_to_rad(0.02), sas::deg_to_rad(0.05)};
  const std::optional<EvaluationResult> from_seed = evaluator.evaluate(seeded, {});
  const std::optional<EvaluationResult> from_ship = evaluator.evaluate(measured, {});
  ASSERT_TRUE(from_seed && from_ship);
  EXPECT_FALSE(from_seed->risk.from_measured_roll);
  EXPECT_TRUE(from_ship->risk.from_measured_roll);
  std::printf("onset at 10 deg: seed %.0f s, measured %.0f s\n", from_seed->risk.time_to_onset_s,
              from_ship->risk.time_to_onset_s);
  ASSERT_TRUE(std::isfinite(from_ship->risk.time_to_onset_s));
  EXPECT_TRUE(!std::isfinite(from_seed->risk.time_to_onset_s) ||
              from_ship->risk.time_to_onset_s < from_seed->risk.time_to_onset_s);
}

}  // namespace
