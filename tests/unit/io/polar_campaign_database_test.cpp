// Schema 2 of the polar database (issue 22): the per-cell statistics and the fingerprint round
// trip exactly, a campaign database of two loadings reads back as two databases, a file cut
// short anywhere is refused naming the file, schema-1 files still read, and a database of
// another vessel or model version, or with an altered fingerprint, is refused naming the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "sas/core/check.h"
#include "sas/io/polar_database_file.h"

namespace sas::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PolarDatabase loading_database(const std::string& loading, double gm) {
  PolarDatabase db;
  db.vessel = "c11";
  db.loading = loading;
  db.gm_m = gm;
  Polar polar;
  polar.sea_state.kind = PolarSeaState::Kind::irregular;
  polar.sea_state.spectrum = "jonswap";
  polar.sea_state.hs_m = 6.0;
  polar.sea_state.tp_s = 12.0;
  polar.sea_state.realisations = 3;
  polar.heading_deg = {0.0, 180.0};
  polar.speed_kn = {0.0, 10.0};
  polar.max_roll_deg = {1.0, 2.0, 30.0, kNaN};
  polar.mean_max_roll_deg = {0.5, 1.5, 20.0, kNaN};
  polar.p95_max_roll_deg = {0.9, 1.9, 29.0, kNaN};
  polar.exceedance_threshold_deg = {15.0, 25.0};
  polar.exceedance_probability = {0.0, 0.0, 2.0 / 3.0, kNaN, 0.0, 0.0, 1.0 / 3.0, kNaN};
  polar.first_exceedance_s = {kNaN, kNaN, 120.5, kNaN};
  polar.first_exceedance_threshold_deg = 25.0;
  polar.realisations_finished = {3, 3, 2, 0};
  db.polars = {polar};
  db.fingerprint = {"c11", loading, kPolarModelVersion, "duration 300 s", "abc", "GM 1.9 m", ""};
  db.fingerprint.digest = polar_fingerprint_digest(db.fingerprint);
  db.campaign.name = "test";
  return db;
}

PolarCampaignDatabase campaign() {
  PolarCampaignDatabase c;
  c.vessel = "c11";
  c.campaign.name = "test";
  c.campaign.hs_m = {6.0};
  c.campaign.tp_s = {12.0};
  c.campaign.headings_mirrored = true;
  c.loadings = {loading_database("LC1", 1.973), loading_database("LC2", 0.987)};
  return c;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

class PolarCampaignFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sas_polar_campaign_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(PolarCampaignFile, StatisticsAndFingerprintRoundTripExactly) {
  const PolarDatabase db = loading_database("LC1", 1.973);
  write_polar_database(path("one.pb"), db);
  const PolarDatabase back = read_polar_database(path("one.pb"));
  const Polar& p = back.polars.front();
  const Polar& q = db.polars.front();
  ASSERT_EQ(p.exceedance_probability.size(), q.exceedance_probability.size());
  for (std::size_t i = 0; i < q.exceedance_probability.size(); ++i)
    EXPECT_TRUE(same(p.exceedance_probability[i], q.exceedance_probability[i])) << i;
  for (std::size_t i = 0; i < q.p95_max_roll_deg.size(); ++i) {
    EXPECT_TRUE(same(p.p95_max_roll_deg[i], q.p95_max_roll_deg[i])) << i;
    EXPECT_TRUE(same(p.first_exceedance_s[i], q.first_exceedance_s[i])) << i;
  }
  EXPECT_EQ(p.exceedance_threshold_deg, q.exceedance_threshold_deg);
  EXPECT_EQ(p.first_exceedance_threshold_deg, 25.0);
  EXPECT_EQ(p.realisations_finished, (std::vector<std::uint32_t>{3, 3, 2, 0}));
  EXPECT_EQ(back.fingerprint.digest, db.fingerprint.digest);
  EXPECT_EQ(back.fingerprint.model_version, kPolarModelVersion);
  EXPECT_EQ(polar_database_refusal(back, "c11"), "");
}

TEST_F(PolarCampaignFile, CampaignDatabaseReadsBackAsOneDatabasePerLoading) {
  write_polar_campaign_database(path("campaign.pb"), campaign());
  const std::vector<PolarDatabase> all = read_polar_databases(path("campaign.pb"));
  ASSERT_EQ(all.size(), 2U);
  EXPECT_EQ(all[0].loading, "LC1");
  EXPECT_EQ(all[1].loading, "LC2");
  EXPECT_DOUBLE_EQ(all[1].gm_m, 0.987);
  EXPECT_EQ(all[1].campaign.name, "test");
  // One loading is asked for where the file has two.
  try {
    read_polar_database(path("campaign.pb"));
    ADD_FAILURE() << "a campaign database read as one loading";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), AllOf(HasSubstr("campaign.pb"), HasSubstr("2 loadings")));
  }
}

TEST_F(PolarCampaignFile, EveryTruncationIsRefusedNamingTheFile) {
  write_polar_campaign_database(path("campaign.pb"), campaign());
  std::ifstream in(path("campaign.pb"), std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_GT(bytes.size(), 100U);
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    std::ofstream(path("cut.pb"), std::ios::binary | std::ios::trunc) << bytes.substr(0, length);
    try {
      read_polar_databases(path("cut.pb"));
      ADD_FAILURE() << "cut to " << length << " of " << bytes.size() << " bytes was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("cut.pb")) << length;
    }
  }
}

TEST_F(PolarCampaignFile, SchemaOneFilesStillRead) {
  const fs::path polars = fs::path(SAS_SOURCE_DIR) / "config" / "polars";
  const PolarDatabase db = read_polar_database((polars / "c11_lc1_regular_h4.pb").string());
  EXPECT_EQ(db.vessel, "c11");
  EXPECT_TRUE(db.fingerprint.digest.empty());
  EXPECT_TRUE(db.polars.front().exceedance_probability.empty());
  EXPECT_EQ(polar_database_refusal(db, "c11"), "");  // no fingerprint: checked by vessel
  EXPECT_THAT(polar_database_refusal(db, "dtc"), HasSubstr("vessel is 'c11'"));
}

TEST_F(PolarCampaignFile, AnotherModelVersionOrAnAlteredFingerprintIsRefusedByName) {
  PolarDatabase db = loading_database("LC1", 1.973);
  db.fingerprint.model_version = "sas-roll-2020-01-01";
  db.fingerprint.digest = polar_fingerprint_digest(db.fingerprint);
  EXPECT_THAT(polar_database_refusal(db, "c11"),
              AllOf(HasSubstr("fingerprint.model_version is 'sas-roll-2020-01-01'"),
                    HasSubstr(kPolarModelVersion)));
  db = loading_database("LC1", 1.973);
  db.fingerprint.model_settings = "duration 1200 s";  // edited without its digest
  EXPECT_THAT(polar_database_refusal(db, "c11"), HasSubstr("fingerprint.digest"));
  db = loading_database("LC1", 1.973);
  EXPECT_THAT(polar_database_refusal(db, "dtc"), HasSubstr("vessel is 'c11', the expected vessel "
                                                           "is 'dtc'"));
}

TEST_F(PolarCampaignFile, StatisticsOfTheWrongSizeAreRefused) {
  PolarDatabase db = loading_database("LC1", 1.973);
  db.polars.front().exceedance_probability.pop_back();
  try {
    write_polar_database(path("bad.pb"), db);
    ADD_FAILURE() << "written";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("exceedance_probability holds 7"), HasSubstr("expected 8")));
  }
  db = loading_database("LC1", 1.973);
  db.polars.front().exceedance_probability[0] = 1.5;
  EXPECT_THROW(write_polar_database(path("bad.pb"), db), InputError);
}

}  // namespace
}  // namespace sas::io
