// Polar lookups against hand-computed values. The polars hold bilinear functions of heading and
// speed (v = 1 + mu / 22.5 deg + 0.2 U / kn) and of the sea state (v = 1 + 0.5 (Hs - 2 m) +
// (Tz - 8 s)), which linear interpolation reproduces exactly, so every expectation is the
// function's value (to 1e-12: rounding only). Outside the axes nothing is extrapolated (NaN,
// provenance none); selection is by loading name, then nearest GM; corrupt or foreign files
// are refused with the reason and the loaded ones kept.
#ifdef SAS_HAVE_RISK
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "sas/core/units.h"
#include "sas/io/polar_database_file.h"
#include "sas/roll_advisor/outputs_v2_conversions.h"
#include "sas/roll_advisor/polar_guidance.h"
#include "sas/roll_advisor/polar_lookup_evaluator.h"

namespace {

using namespace sas::roll_advisor;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

double bilinear(double mu_deg, double speed_kn) { return 1.0 + mu_deg / 22.5 + 0.2 * speed_kn; }

sas::io::Polar heading_speed_polar(double offset = 0.0) {
  sas::io::Polar polar;
  polar.sea_state.kind = sas::io::PolarSeaState::Kind::irregular;
  polar.sea_state.spectrum = "jonswap";
  polar.sea_state.hs_m = 4.0;
  polar.sea_state.tz_s = 10.0;
  polar.heading_deg = {0.0, 90.0, 180.0};
  polar.speed_kn = {0.0, 10.0};
  for (double mu : polar.heading_deg) {
    for (double u : polar.speed_kn) polar.max_roll_deg.push_back(bilinear(mu, u) + offset);
  }
  return polar;
}

sas::io::PolarDatabase database(std::string loading, double gm) {
  sas::io::PolarDatabase db;
  db.vessel = "c11";
  db.loading = std::move(loading);
  db.gm_m = gm;
  db.polars.push_back(heading_speed_polar());
  return db;
}

TEST(PolarLookup, LocateBracketsAndRefusesOutside) {
  const AxisPosition mid = locate({2.0, 6.0, 10.0}, 7.0, 0.0);
  EXPECT_TRUE(mid.inside);
  EXPECT_EQ(mid.index, 1U);
  EXPECT_DOUBLE_EQ(mid.fraction, 0.25);
  const AxisPosition top = locate({2.0, 6.0, 10.0}, 10.0, 0.0);
  EXPECT_TRUE(top.inside);
  EXPECT_EQ(top.index, 1U);
  EXPECT_DOUBLE_EQ(top.fraction, 1.0);
  EXPECT_FALSE(locate({2.0, 6.0}, 6.0001, 0.5).inside);  // tolerance is for one-value axes
  EXPECT_TRUE(locate({4.0}, 4.3, 0.1).inside);           // 7.5 % off, 10 % allowed
  EXPECT_FALSE(locate({4.0}, 4.5, 0.1).inside);          // 12.5 % off
}

TEST(PolarLookup, BilinearInHeadingAndSpeedFoldsPortOntoStarboard) {
  const sas::io::Polar polar = heading_speed_polar();
  EXPECT_NEAR(interpolate_polar(polar, polar.max_roll_deg, 135.0, 5.0), bilinear(135.0, 5.0),
              1e-12);  // 8
  EXPECT_NEAR(interpolate_polar(polar, polar.max_roll_deg, 45.0, 2.5), 3.5, 1e-12);
  // 225 deg (waves from port) is 135 deg on a database of 0..180 deg.
  EXPECT_NEAR(interpolate_polar(polar, polar.max_roll_deg, 225.0, 5.0), 8.0, 1e-12);
  EXPECT_TRUE(std::isnan(interpolate_polar(polar, polar.max_roll_deg, 135.0, 12.0)));
  sas::io::Polar unfinished = polar;
  unfinished.max_roll_deg[5] = std::nan("");  // 180 deg, 10 kn did not finish
  EXPECT_TRUE(std::isnan(interpolate_polar(unfinished, unfinished.max_roll_deg, 135.0, 5.0)));
  // An exact grid point does not need its neighbours.
  EXPECT_NEAR(interpolate_polar(unfinished, unfinished.max_roll_deg, 90.0, 0.0), 5.0, 1e-12);
}

TEST(PolarLookup, SeaStateBlendIsBilinearInHsAndTzAndFlagsOutside) {
  sas::io::PolarDatabase db = database("LC1", 1.973);
  db.polars.clear();
  for (double hs : {2.0, 6.0}) {
    for (double tz : {8.0, 12.0}) {
      sas::io::Polar polar = heading_speed_polar();
      polar.sea_state.hs_m = hs;
      polar.sea_state.tz_s = tz;
      polar.max_roll_deg.assign(polar.max_roll_deg.size(), 1.0 + 0.5 * (hs - 2.0) + (tz - 8.0));
      db.polars.push_back(polar);
    }
  }
  PolarSeaQuery sea;
  sea.hs_m = 3.0;
  sea.tp_s = 14.0;  // not the key: these polars give Tz
  sea.tz_s = 11.0;
  const SeaStateBlend blend = blend_sea_state(db, sea, 0.0);
  ASSERT_EQ(blend.polars.size(), 4U) << blend.reason;
  EXPECT_EQ(blend.family, "irregular jonswap (Hs, Tz)");
  EXPECT_NEAR(blended_value(blend, 100.0, 3.0).mean_max_roll_deg, 4.5, 1e-12);

  sea.hs_m = 7.0;
  const SeaStateBlend outside = blend_sea_state(db, sea, 0.5);
  EXPECT_TRUE(outside.polars.empty());
  EXPECT_THAT(outside.reason, HasSubstr("sea state outside the database"));
  EXPECT_THAT(outside.reason, HasSubstr("Hs 7 m"));
  EXPECT_TRUE(std::isnan(blended_value(outside, 100.0, 3.0).mean_max_roll_deg));

  db.polars.pop_back();  // (6 m, 12 s) missing
  sea.hs_m = 3.0;
  const SeaStateBlend holed = blend_sea_state(db, sea, 0.0);
  EXPECT_TRUE(holed.polars.empty());
  EXPECT_THAT(holed.reason, HasSubstr("no polar at 6 m, Tz 12 s"));
}

TEST(PolarLookup, RegularPolarsServeAsTheDesignWaveProxy) {
  sas::io::PolarDatabase db = database("LC1", 1.973);
  sas::io::Polar& polar = db.polars.front();
  polar.sea_state = {};
  polar.sea_state.kind = sas::io::PolarSeaState::Kind::regular;
  polar.sea_state.wave_height_m = 4.0;
  polar.sea_state.wave_frequency_rad_s = 2.0 * sas::kPi / 13.0;
  PolarSeaQuery sea;
  sea.hs_m = 4.2;
  sea.tp_s = 13.5;
  sea.tz_s = 10.0;
  const SeaStateBlend blend = blend_sea_state(db, sea, 0.1);
  ASSERT_EQ(blend.polars.size(), 1U) << blend.reason;
  EXPECT_EQ(blend.family, "regular waves (H = Hs, T = Tp)");
}

TEST(PolarLookup, QueryTzComesFromTheSpectrum) {
  // The bundled survey polar was run at Tz 12.95 s, which the survey turned into Tp 16.658 s by
  // root finding on the JONSWAP moments (gamma 3.3): going back through the moments must meet it.
  WaveSpectrum spectrum;
  spectrum.type = SpectrumType::kJonswap;
  spectrum.partitions.push_back(
      {WavePartitionKind::kSwell, 4.0, 16.658108052113722, 0.5, 0.0, 3.3});
  const PolarSeaQuery query = polar_sea_query(spectrum);
  EXPECT_NEAR(query.tz_s, 12.95, 1e-6);
  EXPECT_DOUBLE_EQ(query.wave_direction_from_rad, 0.5);
}

TEST(PolarLookup, CatalogueRejectsCorruptAndForeignFilesAndKeepsTheRest) {
  PolarCatalogue catalogue;
  const fs::path polars = fs::path(SAS_SOURCE_DIR) / "config" / "polars";
  for (const char* name : {"c11_lc1_jonswap_hs4_tz12.95_1realisation.pb", "c11_lc1_regular_h4.pb",
                           "c11_lc2_regular_h4.pb"}) {
    EXPECT_EQ(catalogue.load(polars / name, "c11"), "") << name;
  }
  const fs::path corrupt =
      fs::temp_directory_path() / ("corrupt_polar_" + std::to_string(::getpid()));
  std::ofstream(corrupt) << "not a polar database";
  EXPECT_THAT(catalogue.load(corrupt, "c11"), HasSubstr("polar database rejected: "));
  fs::remove(corrupt);
  EXPECT_THAT(catalogue.add(database("LC1", 1.0), "other.pb", "dtc"),
              HasSubstr("polar database other.pb rejected: vessel is 'c11', the service's vessel "
                        "is 'dtc'"));
  sas::io::PolarDatabase bad = database("LC1", 1.0);
  bad.polars.front().max_roll_deg[0] = -1.0;
  EXPECT_THAT(catalogue.add(bad, "bad.pb", "c11"), HasSubstr("bad.pb rejected"));
  EXPECT_EQ(catalogue.entries().size(), 3U);

  // By name first (nearest GM among the LC1 ones), else by the nearest GM.
  EXPECT_EQ(catalogue.select("LC2", 1.9)->database.loading, "LC2");
  EXPECT_EQ(catalogue.select("LC1", 1.9)->name, "c11_lc1_jonswap_hs4_tz12.95_1realisation.pb");
  EXPECT_EQ(catalogue.select("ballast", 1.2)->database.loading, "LC2");
  EXPECT_EQ(catalogue.select("ballast", 1.6)->database.loading, "LC1");
}

TEST(PolarLookup, LookupLaysOutTrueHeadingsAndMarksLiveDisagreement) {
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.add(database("LC1", 1.973), "test.pb", "c11"), "");
  PolarSettings settings;
  settings.roll_threshold_rad = sas::deg_to_rad(8.0);
  settings.disagreement_tolerance_rad = sas::deg_to_rad(2.0);
  settings.heading_step_rad = sas::deg_to_rad(90.0);
  settings.single_value_tolerance = 0.1;
  PolarSeaQuery sea;
  sea.hs_m = 4.0;
  sea.tp_s = 12.0;
  sea.tz_s = 10.0;
  sea.wave_direction_from_rad = 0.0;  // from the north
  std::vector<LiveTrack> live(3);
  live[0] = {0.0,
             sas::kn_to_m_s(10.0),
             sas::deg_to_rad(12.0),
             sas::deg_to_rad(14.0),
             {{sas::deg_to_rad(8.0), 0.75}},
             true};
  live[1] = {sas::deg_to_rad(80.0), sas::kn_to_m_s(9.0),           sas::deg_to_rad(2.0),
             sas::deg_to_rad(3.0),  {{sas::deg_to_rad(8.0), 0.0}}, false};
  live[2] = {0.0, sas::kn_to_m_s(30.0), 0.1, 0.1, {}, false};  // beyond the grid: not placed
  std::string flag = "unset";
  const PolarLookup lookup =
      make_polar_lookup(catalogue.entries().front(), sea, live, settings, &flag);
  EXPECT_EQ(flag, "");
  ASSERT_EQ(lookup.headings_rad.size(), 4U);
  ASSERT_EQ(lookup.speeds_m_s.size(), 2U);
  ASSERT_EQ(lookup.cells.size(), 8U);
  // True heading 0 meets the waves head on (mu 180), 90 and 270 have them abeam, 180 following.
  const double expected_deg[2][4] = {{9.0, 5.0, 1.0, 5.0}, {11.0, 7.0, 3.0, 7.0}};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      const PolarCell& cell = lookup.cells[i * 4 + j];
      const bool live_cell = i == 1 && j <= 1;
      if (live_cell) continue;
      EXPECT_NEAR(sas::rad_to_deg(cell.max_roll_rad), expected_deg[i][j], 1e-9) << i << j;
      EXPECT_EQ(cell.provenance, PolarProvenance::kDatabase);
      EXPECT_EQ(cell.not_recommended, expected_deg[i][j] > 8.0);
      EXPECT_TRUE(std::isnan(cell.exceedance_probability));
    }
  }
  // The current track (0 deg, 10 kn): live 12 deg against the database's 11: agrees.
  const PolarCell& current = lookup.cells[4];
  EXPECT_EQ(current.provenance, PolarProvenance::kDatabaseAndLive);
  EXPECT_NEAR(sas::rad_to_deg(current.max_roll_rad), 12.0, 1e-9);
  EXPECT_DOUBLE_EQ(current.exceedance_probability, 0.75);
  EXPECT_TRUE(current.not_recommended);
  EXPECT_FALSE(current.live_disagrees);
  // The alternative (80 deg, 9 kn) lands in (90 deg, 10 kn); the database AT the track
  // (mu 260 = 100 deg folded, 9 kn) is 1 + 100/22.5 + 1.8 = 7.24 deg, live 2 deg: disagrees.
  const PolarCell& alternative = lookup.cells[5];
  EXPECT_EQ(alternative.provenance, PolarProvenance::kDatabaseAndLive);
  EXPECT_NEAR(sas::rad_to_deg(alternative.max_roll_rad), 2.0, 1e-9);
  EXPECT_TRUE(alternative.live_disagrees);
  EXPECT_FALSE(alternative.not_recommended);

  // A sea outside the database: every database cell is flagged, the live ones stay.
  sea.hs_m = 8.0;
  const PolarLookup outside =
      make_polar_lookup(catalogue.entries().front(), sea, live, settings, &flag);
  EXPECT_THAT(flag, HasSubstr("outside"));
  EXPECT_EQ(outside.cells[0].provenance, PolarProvenance::kNone);
  EXPECT_TRUE(std::isnan(outside.cells[0].max_roll_rad));
  EXPECT_EQ(outside.cells[4].provenance, PolarProvenance::kLiveEnsemble);
  EXPECT_FALSE(outside.cells[4].live_disagrees);
}

// An inner evaluator with one live track (true heading 0, 10 kn, 12 deg expected).
class LiveEvaluator final : public RiskEvaluator {
 public:
  std::optional<EvaluationResult> evaluate(const EvaluationInputs&, std::stop_token) override {
    EvaluationResult result;
    result.risk.condition.gm_m = 1.973;
    result.live.push_back(
        {0.0, sas::kn_to_m_s(10.0), sas::deg_to_rad(12.0), sas::deg_to_rad(14.0), {}, true});
    return result;
  }
  EvaluatorStatus status() const override { return {true, "inner"}; }
};

TEST(PolarLookup, EvaluatorAddsTheLookupAndReportsRejectedFiles) {
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.add(database("LC1", 1.973), "lc1.pb", "c11"), "");
  PolarSettings settings;
  settings.roll_threshold_rad = sas::deg_to_rad(8.0);
  settings.disagreement_tolerance_rad = sas::deg_to_rad(2.0);
  settings.heading_step_rad = sas::deg_to_rad(90.0);
  settings.single_value_tolerance = 0.1;
  LiveEvaluator inner;
  PolarLookupEvaluator evaluator(inner, catalogue, settings, {"polar database x.pb rejected: y"});
  EvaluationInputs inputs;
  inputs.loading.name = "LC1";
  inputs.loading.gm_m = 1.973;
  inputs.spectrum.type = SpectrumType::kJonswap;
  // Hs 4 m, Tp 12.8 s, gamma 3.3: Tz about 10 s, the database's one sea state (within 10 %).
  inputs.spectrum.partitions.push_back({WavePartitionKind::kSwell, 4.0, 12.8, 0.0, 0.0, 3.3});
  const std::optional<EvaluationResult> result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result && result->polar);
  EXPECT_EQ(evaluator.last_flag(), "");
  EXPECT_EQ(result->polar->database_name, "lc1.pb");
  EXPECT_EQ(result->polar->cells[4].provenance, PolarProvenance::kDatabaseAndLive);
  EXPECT_NEAR(sas::rad_to_deg(result->polar->cells[4].max_roll_rad), 12.0, 1e-9);
  const EvaluatorStatus status = evaluator.status();
  EXPECT_TRUE(status.ready);
  EXPECT_EQ(status.reason, "inner; polar database x.pb rejected: y");
}

TEST(PolarLookup, FailedLookupKeepsTheLiveRiskAndSaysWhy) {
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.add(database("LC1", 1.973), "lc1.pb", "c11"), "");
  LiveEvaluator inner;
  // Tz within 10 % of the database's one sea state is inside it (as in the test above): a sea
  // outside it is reported in health too (issue 22), which is not what this test is about.
  PolarSettings settings;
  settings.single_value_tolerance = 0.1;
  PolarLookupEvaluator evaluator(inner, catalogue, settings, {});
  EvaluationInputs inputs;
  inputs.loading.name = "LC1";
  inputs.loading.gm_m = 1.973;
  inputs.spectrum.type = SpectrumType::kJonswap;  // a partition without energy: no sea to ask
  inputs.spectrum.partitions.push_back({WavePartitionKind::kSwell, 0.0, 12.8, 0.0, 0.0, 3.3});
  const std::optional<EvaluationResult> result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result);
  EXPECT_FALSE(result->polar);
  ASSERT_EQ(result->live.size(), 1U);
  EXPECT_NEAR(sas::rad_to_deg(result->live[0].expected_max_roll_rad), 12.0, 1e-9);
  EXPECT_THAT(evaluator.status().reason,
              HasSubstr("no polar: polar lookup: the spectrum has no parametric partition"));

  // The next sea the databases can answer clears it.
  inputs.spectrum.partitions[0].hs_m = 4.0;
  ASSERT_TRUE(evaluator.evaluate(inputs, {}));
  EXPECT_EQ(evaluator.status().reason, "inner");
}

// Issue 22: a sea outside the databases is said in the lookup (cells without data, the reason)
// and in health, and the live risk stays; a sea inside clears it.
TEST(PolarLookup, SeaOutsideTheDatabasesIsSaidInHealthAndTheLiveRiskStays) {
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.add(database("LC1", 1.973), "lc1.pb", "c11"), "");
  LiveEvaluator inner;
  PolarSettings settings;
  settings.single_value_tolerance = 0.1;
  settings.heading_step_rad = sas::deg_to_rad(90.0);
  PolarLookupEvaluator evaluator(inner, catalogue, settings, {});
  EvaluationInputs inputs;
  inputs.loading.name = "LC1";
  inputs.loading.gm_m = 1.973;
  inputs.spectrum.type = SpectrumType::kJonswap;
  inputs.spectrum.partitions.push_back({WavePartitionKind::kSwell, 9.0, 12.8, 0.0, 0.0, 3.3});
  std::optional<EvaluationResult> result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result && result->polar);
  EXPECT_EQ(result->polar->cells[1].provenance, PolarProvenance::kNone);
  ASSERT_EQ(result->live.size(), 1U);
  EXPECT_THAT(evaluator.status().reason,
              HasSubstr("inner; polar: sea state outside the database (irregular jonswap (Hs, "
                        "Tz)): Hs 9 m"));
  // The lookup itself says so too (PolarLookupV2), through the DDS form.
  EXPECT_THAT(polar_from_dds(to_dds_v2(*result->polar)).database_reason,
              HasSubstr("sea state outside the database (irregular jonswap (Hs, Tz)): Hs 9 m"));
  inputs.spectrum.partitions[0].hs_m = 4.0;
  result = evaluator.evaluate(inputs, {});
  ASSERT_TRUE(result && result->polar);
  EXPECT_EQ(evaluator.status().reason, "inner");
  EXPECT_EQ(result->polar->database_reason, "");
}

}  // namespace
#endif  // SAS_HAVE_RISK
