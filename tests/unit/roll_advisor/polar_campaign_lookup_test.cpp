// The service's lookup in a campaign database (issue 22), against hand-computed values: polars
// holding functions that linear interpolation reproduces exactly (roll v = 1 + mu / 22.5 deg +
// 0.2 U / kn, P = v / 40), so every expectation is the function's value to 1e-12 (rounding).
// GM interpolation between the two loadings that bracket it (linear in GM), the nearest one named
// where none brackets; P(exceed) from the statistics at the service's threshold, NaN where the
// database keeps none; a full lookup over every true heading and speed of the range; a campaign
// file loading every loading; a stale (other model version) or foreign database refused by name.
#ifdef SAS_HAVE_RISK
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "sas/core/units.h"
#include "sas/io/polar_database_file.h"
#include "sas/roll_advisor/polar_guidance.h"

namespace {

using namespace sas::roll_advisor;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

double roll(double mu_deg, double speed_kn) { return 1.0 + mu_deg / 22.5 + 0.2 * speed_kn; }

sas::io::PolarDatabase database(const std::string& loading, double gm, double offset) {
  sas::io::Polar polar;
  polar.sea_state.kind = sas::io::PolarSeaState::Kind::irregular;
  polar.sea_state.spectrum = "jonswap";
  polar.sea_state.hs_m = 6.0;
  polar.sea_state.tp_s = 12.0;
  polar.heading_deg = {0.0, 90.0, 180.0};
  polar.speed_kn = {0.0, 10.0};
  polar.exceedance_threshold_deg = {25.0};
  for (double mu : polar.heading_deg) {
    for (double u : polar.speed_kn) {
      polar.max_roll_deg.push_back(roll(mu, u) + offset);
      polar.exceedance_probability.push_back((roll(mu, u) + offset) / 40.0);
    }
  }
  polar.mean_max_roll_deg = polar.max_roll_deg;
  sas::io::PolarDatabase db;
  db.vessel = "c11";
  db.loading = loading;
  db.gm_m = gm;
  db.polars = {polar};
  db.fingerprint = {"c11", loading, sas::io::kPolarModelVersion, "", "", "", ""};
  db.fingerprint.digest = sas::io::polar_fingerprint_digest(db.fingerprint);
  return db;
}

PolarSettings settings(double heading_step_deg) {
  PolarSettings s;
  s.roll_threshold_rad = sas::deg_to_rad(25.0);
  s.disagreement_tolerance_rad = sas::deg_to_rad(5.0);
  s.heading_step_rad = sas::deg_to_rad(heading_step_deg);
  s.single_value_tolerance = 0.05;
  return s;
}

PolarSeaQuery sea() {
  PolarSeaQuery q;
  q.hs_m = 6.0;
  q.tp_s = 12.0;
  q.wave_direction_from_rad = 0.0;  // from the north: true heading h meets mu = 180 - h
  return q;
}

TEST(PolarCampaignLookup, GmBetweenTwoLoadingsIsInterpolatedLinearly) {
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.add(database("LC1", 2.0, 0.0), "a.pb (LC1)", "c11"), "");
  ASSERT_EQ(catalogue.add(database("LC2", 1.0, 10.0), "a.pb (LC2)", "c11"), "");
  // GM 1.25 m: a quarter of the way from LC2 (1.0 m) to LC1 (2.0 m): 0.75 of LC2's +10.
  const PolarCatalogue::LoadingBlend blend = catalogue.blend_loading("ballast", 1.25);
  ASSERT_EQ(blend.entries.size(), 2U);
  EXPECT_EQ(blend.reason, "");
  std::string reason = "unset";
  const PolarLookup lookup =
      make_polar_lookup(blend, "ballast", 1.25, sea(), {}, settings(90.0), &reason);
  EXPECT_EQ(reason, "");
  EXPECT_EQ(lookup.loading_name, "ballast");
  EXPECT_DOUBLE_EQ(lookup.gm_m, 1.25);
  ASSERT_EQ(lookup.cells.size(), 4U * 2U);
  // Speed 10 kn (row 1), true heading 90 deg: mu 90 deg.
  const PolarCell& cell = lookup.cells[1 * 4 + 1];
  EXPECT_NEAR(sas::rad_to_deg(cell.max_roll_rad), roll(90.0, 10.0) + 7.5, 1e-12);
  EXPECT_NEAR(cell.exceedance_probability, (roll(90.0, 10.0) + 7.5) / 40.0, 1e-12);
  EXPECT_EQ(cell.provenance, PolarProvenance::kDatabase);

  // By name: that loading alone.
  const PolarCatalogue::LoadingBlend named = catalogue.blend_loading("LC2", 1.25);
  ASSERT_EQ(named.entries.size(), 1U);
  EXPECT_EQ(named.entries.front()->database.loading, "LC2");
  // Outside the loadings' GM: the nearest, and the reason says it is not interpolated.
  const PolarCatalogue::LoadingBlend outside = catalogue.blend_loading("deep", 2.4);
  ASSERT_EQ(outside.entries.size(), 1U);
  EXPECT_EQ(outside.entries.front()->database.loading, "LC1");
  EXPECT_THAT(outside.reason, HasSubstr("GM 2.4 m is not between two databases' GM (1..2 m)"));
  make_polar_lookup(outside, "deep", 2.4, sea(), {}, settings(90.0), &reason);
  EXPECT_THAT(reason, HasSubstr("not interpolated in GM"));
}

TEST(PolarCampaignLookup, FullLookupCoversEveryHeadingAndSpeedWithProbabilities) {
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.add(database("LC1", 2.0, 0.0), "a.pb", "c11"), "");
  const PolarLookup lookup =
      make_polar_lookup(catalogue.entries().front(), sea(), {}, settings(5.0));
  ASSERT_EQ(lookup.headings_rad.size(), 72U);
  ASSERT_EQ(lookup.cells.size(), 72U * 2U);
  for (std::size_t i = 0; i < lookup.cells.size(); ++i) {
    const PolarCell& cell = lookup.cells[i];
    ASSERT_EQ(cell.provenance, PolarProvenance::kDatabase) << i;
    // True heading h from the north in waves from the north: mu = 180 - h, folded onto 0..180.
    const double h = sas::rad_to_deg(lookup.headings_rad[i % 72]);
    const double mu = std::abs(180.0 - h);
    const double u = sas::m_s_to_kn(lookup.speeds_m_s[i / 72]);
    EXPECT_NEAR(sas::rad_to_deg(cell.max_roll_rad), roll(mu, u), 1e-9) << h << " " << u;
    EXPECT_NEAR(cell.exceedance_probability, roll(mu, u) / 40.0, 1e-12);
    EXPECT_EQ(cell.not_recommended, roll(mu, u) > 25.0);
  }
  // A threshold the database keeps no probability for: NaN, the roll still there.
  PolarSettings other = settings(5.0);
  other.roll_threshold_rad = sas::deg_to_rad(15.0);
  const PolarLookup no_p = make_polar_lookup(catalogue.entries().front(), sea(), {}, other);
  EXPECT_TRUE(std::isnan(no_p.cells[0].exceedance_probability));
  EXPECT_FALSE(std::isnan(no_p.cells[0].max_roll_rad));
}

TEST(PolarCampaignLookup, CampaignFileLoadsEveryLoadingAndStaleOrForeignOnesAreRefused) {
  const fs::path dir =
      fs::temp_directory_path() / ("sas_campaign_lookup_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  sas::io::PolarCampaignDatabase campaign;
  campaign.vessel = "c11";
  campaign.campaign.name = "test";
  campaign.loadings = {database("LC1", 2.0, 0.0), database("LC2", 1.0, 10.0)};
  sas::io::write_polar_campaign_database((dir / "c.pb").string(), campaign);
  PolarCatalogue catalogue;
  ASSERT_EQ(catalogue.load(dir / "c.pb", "c11"), "");
  ASSERT_EQ(catalogue.entries().size(), 2U);
  EXPECT_EQ(catalogue.entries()[1].name, "c.pb (LC2)");
  EXPECT_THAT(catalogue.load(dir / "c.pb", "dtc"), HasSubstr("vessel is 'c11'"));

  // Another model version: refused naming the field; a campaign refused as a whole.
  campaign.loadings[1].fingerprint.model_version = "sas-roll-2020-01-01";
  campaign.loadings[1].fingerprint.digest =
      sas::io::polar_fingerprint_digest(campaign.loadings[1].fingerprint);
  sas::io::write_polar_campaign_database((dir / "stale.pb").string(), campaign);
  EXPECT_THAT(catalogue.load(dir / "stale.pb", "c11"),
              HasSubstr("stale.pb (LC2) rejected: fingerprint.model_version is "
                        "'sas-roll-2020-01-01'"));
  EXPECT_EQ(catalogue.entries().size(), 2U);  // the loaded campaign kept, none of the stale one
  fs::remove_all(dir);
}

}  // namespace
#endif  // SAS_HAVE_RISK
