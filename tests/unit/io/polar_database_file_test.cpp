// The polar database file: a bit-exact round trip (NaN for an unfinished run included) and the
// rejection of each kind of bad file, with messages naming the file, the field and the value.
#include "sas/io/polar_database_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "polar_database.pb.h"
#include "sas/core/check.h"

namespace sas::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

PolarDatabase small_database() {
  PolarDatabase db;
  db.vessel = "C11";
  db.loading = "LC1";
  db.displacement_t = 69000.0;
  db.gm_m = 1.9;
  db.kg_m = 18.1;
  db.lpp_m = 262.0;
  db.natural_roll_period_s = 25.7;
  db.provenance = {"2026-12-13T17:00:00Z",
                   "0.1.0",
                   "sas survey --heading 0:180:90",
                   "abc123",
                   1200.0,
                   0.05,
                   "ikeda",
                   1.0};
  Polar regular;
  regular.sea_state.kind = PolarSeaState::Kind::regular;
  regular.sea_state.lambda_over_lpp = 1.0;
  regular.sea_state.wave_height_m = 4.0;
  regular.sea_state.wave_frequency_rad_s = 0.485;
  regular.heading_deg = {0.0, 90.0, 180.0};
  regular.speed_kn = {0.0, 7.5};
  regular.max_roll_deg = {1.0, 2.0, 3.0, kNaN, 30.5, 12.25};
  regular.capsized = {false, false, false, false, true, false};
  Polar irregular;
  irregular.sea_state.kind = PolarSeaState::Kind::irregular;
  irregular.sea_state.spectrum = "jonswap";
  irregular.sea_state.hs_m = 4.0;
  irregular.sea_state.tz_s = 12.95;
  irregular.sea_state.gamma = 3.3;
  irregular.sea_state.components = 41;
  irregular.sea_state.realisations = 5;
  irregular.heading_deg = {180.0};
  irregular.speed_kn = {0.0, 5.0, 10.0};
  irregular.max_roll_deg = {20.0, 10.0, 5.0};
  irregular.mean_max_roll_deg = {15.0, 8.0, 4.0};
  irregular.significant_roll_deg = {9.0, 5.0, 2.0};
  db.polars = {regular, irregular};
  return db;
}

class PolarFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sas_polar_db_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes `db` bypassing validation, as a foreign or corrupted writer would.
  void write_raw(const std::string& file,
                 const std::function<void(polar::v1::PolarDatabase&)>& edit) const {
    const std::string good = path("good.polar");
    write_polar_database(good, small_database());
    polar::v1::PolarDatabase message;
    std::ifstream in(good, std::ios::binary);
    ASSERT_TRUE(message.ParseFromIstream(&in));
    edit(message);
    std::ofstream out(file, std::ios::binary);
    ASSERT_TRUE(message.SerializeToOstream(&out));
  }

  std::string read_error(const std::string& file) const {
    try {
      read_polar_database(file);
    } catch (const InputError& error) {
      return error.what();
    }
    return "no error";
  }

  fs::path dir_;
};

TEST_F(PolarFile, RoundTripsExactly) {
  const PolarDatabase db = small_database();
  write_polar_database(path("c11.polar"), db);
  const PolarDatabase back = read_polar_database(path("c11.polar"));
  EXPECT_EQ(back.vessel, "C11");
  EXPECT_EQ(back.loading, "LC1");
  EXPECT_EQ(back.displacement_t, db.displacement_t);
  EXPECT_EQ(back.gm_m, db.gm_m);
  EXPECT_EQ(back.kg_m, db.kg_m);
  EXPECT_EQ(back.lpp_m, db.lpp_m);
  EXPECT_EQ(back.natural_roll_period_s, db.natural_roll_period_s);
  EXPECT_EQ(back.provenance.created_utc, db.provenance.created_utc);
  EXPECT_EQ(back.provenance.software_version, db.provenance.software_version);
  EXPECT_EQ(back.provenance.command_line, db.provenance.command_line);
  EXPECT_EQ(back.provenance.hydro_fingerprint, db.provenance.hydro_fingerprint);
  EXPECT_EQ(back.provenance.duration_s, db.provenance.duration_s);
  EXPECT_EQ(back.provenance.dt_s, db.provenance.dt_s);
  EXPECT_EQ(back.provenance.damping, db.provenance.damping);
  EXPECT_EQ(back.provenance.damping_multiplier, db.provenance.damping_multiplier);
  ASSERT_EQ(back.polars.size(), 2u);

  const Polar& regular = back.polars[0];
  EXPECT_EQ(regular.sea_state.kind, PolarSeaState::Kind::regular);
  EXPECT_EQ(regular.sea_state.lambda_over_lpp, 1.0);
  EXPECT_EQ(regular.sea_state.wave_height_m, 4.0);
  EXPECT_EQ(regular.sea_state.wave_frequency_rad_s, 0.485);
  EXPECT_EQ(regular.heading_deg, db.polars[0].heading_deg);
  EXPECT_EQ(regular.speed_kn, db.polars[0].speed_kn);
  ASSERT_EQ(regular.max_roll_deg.size(), 6u);
  EXPECT_TRUE(std::isnan(regular.at(1, 1)));  // the unfinished run stays NaN
  EXPECT_EQ(regular.at(2, 0), 30.5);
  EXPECT_EQ(regular.at(2, 1), 12.25);
  EXPECT_EQ(regular.capsized, db.polars[0].capsized);
  EXPECT_TRUE(regular.mean_max_roll_deg.empty());

  const Polar& irregular = back.polars[1];
  EXPECT_EQ(irregular.sea_state.kind, PolarSeaState::Kind::irregular);
  EXPECT_EQ(irregular.sea_state.spectrum, "jonswap");
  EXPECT_EQ(irregular.sea_state.hs_m, 4.0);
  EXPECT_EQ(irregular.sea_state.tz_s, 12.95);
  EXPECT_EQ(irregular.sea_state.gamma, 3.3);
  EXPECT_EQ(irregular.sea_state.components, 41u);
  EXPECT_EQ(irregular.sea_state.realisations, 5u);
  EXPECT_EQ(irregular.max_roll_deg, db.polars[1].max_roll_deg);
  EXPECT_EQ(irregular.mean_max_roll_deg, db.polars[1].mean_max_roll_deg);
  EXPECT_EQ(irregular.significant_roll_deg, db.polars[1].significant_roll_deg);
}

TEST_F(PolarFile, RejectsAMissingFile) {
  EXPECT_THAT(read_error(path("absent.polar")),
              AllOf(HasSubstr("absent.polar"), HasSubstr("cannot open")));
}

TEST_F(PolarFile, RejectsAnUnparsableFile) {
  std::ofstream(path("junk.polar"), std::ios::binary) << "\xff\xff\xff\xff";
  EXPECT_THAT(read_error(path("junk.polar")),
              AllOf(HasSubstr("junk.polar"), HasSubstr("not a polar database")));
  std::ofstream(path("text.polar")) << "hello";
  EXPECT_THAT(read_error(path("text.polar")),
              AllOf(HasSubstr("text.polar"), HasSubstr("not a polar database")));
}

TEST_F(PolarFile, RejectsAnotherSchemaVersionNamingBoth) {
  write_raw(path("v3.polar"), [](auto& m) { m.set_schema_version(3); });
  EXPECT_THAT(read_error(path("v3.polar")),
              AllOf(HasSubstr("v3.polar"), HasSubstr("schema_version 3"),
                    HasSubstr("reads schema_version 1..2")));
}

TEST_F(PolarFile, RejectsValuesThatDoNotFillTheGrid) {
  write_raw(path("short.polar"),
            [](auto& m) { m.mutable_polars(0)->mutable_max_roll_deg()->RemoveLast(); });
  EXPECT_THAT(read_error(path("short.polar")),
              AllOf(HasSubstr("short.polar"), HasSubstr("polar 0"),
                    HasSubstr("max_roll_deg holds 5"), HasSubstr("expected 6")));
  write_raw(path("capsized.polar"), [](auto& m) { m.mutable_polars(0)->add_capsized(true); });
  EXPECT_THAT(read_error(path("capsized.polar")), HasSubstr("capsized holds 7"));
  write_raw(path("mean.polar"), [](auto& m) { m.mutable_polars(1)->add_mean_max_roll_deg(1.0); });
  EXPECT_THAT(read_error(path("mean.polar")),
              AllOf(HasSubstr("polar 1"), HasSubstr("mean_max_roll_deg holds 4")));
}

TEST_F(PolarFile, RejectsAxesOutOfOrder) {
  write_raw(path("headings.polar"), [](auto& m) { m.mutable_polars(0)->set_heading_deg(2, 45.0); });
  EXPECT_THAT(read_error(path("headings.polar")),
              AllOf(HasSubstr("headings.polar"),
                    HasSubstr("heading_deg must be strictly increasing"), HasSubstr("90 then 45")));
  write_raw(path("speeds.polar"), [](auto& m) { m.mutable_polars(1)->set_speed_kn(2, 5.0); });
  EXPECT_THAT(read_error(path("speeds.polar")),
              AllOf(HasSubstr("polar 1"), HasSubstr("speed_kn must be strictly increasing")));
  write_raw(path("range.polar"), [](auto& m) { m.mutable_polars(0)->set_heading_deg(2, 400.0); });
  EXPECT_THAT(read_error(path("range.polar")),
              HasSubstr("heading_deg[2] must be finite and in 0..360, got 400"));
}

TEST_F(PolarFile, RejectsEmptyAxes) {
  write_raw(path("empty.polar"), [](auto& m) {
    m.mutable_polars(1)->clear_heading_deg();
    m.mutable_polars(1)->clear_max_roll_deg();
  });
  EXPECT_THAT(read_error(path("empty.polar")), AllOf(HasSubstr("empty.polar"), HasSubstr("polar 1"),
                                                     HasSubstr("heading_deg is empty")));
  write_raw(path("none.polar"), [](auto& m) { m.clear_polars(); });
  EXPECT_THAT(read_error(path("none.polar")), HasSubstr("polars is empty"));
}

TEST_F(PolarFile, RejectsNegativeOrInfiniteRollButKeepsNaN) {
  write_raw(path("negative.polar"),
            [](auto& m) { m.mutable_polars(0)->set_max_roll_deg(2, -3.0); });
  EXPECT_THAT(read_error(path("negative.polar")),
              AllOf(HasSubstr("negative.polar"), HasSubstr("max_roll_deg[2] must be >= 0 deg"),
                    HasSubstr("got -3")));
  write_raw(path("inf.polar"), [](auto& m) {
    m.mutable_polars(1)->set_significant_roll_deg(0, std::numeric_limits<double>::infinity());
  });
  EXPECT_THAT(read_error(path("inf.polar")),
              AllOf(HasSubstr("significant_roll_deg[0]"), HasSubstr("got inf")));
}

TEST_F(PolarFile, ValidatesBeforeWriting) {
  PolarDatabase db = small_database();
  db.polars[0].max_roll_deg.pop_back();
  try {
    write_polar_database(path("bad.polar"), db);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), AllOf(HasSubstr("bad.polar"), HasSubstr("max_roll_deg holds 5")));
  }
  EXPECT_FALSE(fs::exists(path("bad.polar")));
}

}  // namespace
}  // namespace sas::io
