// The durable-state file (services/roll_advisor/durable_state.h): every field survives a write
// and a read, writes replace the file atomically, and a file that is corrupt, of another
// schema version or with an unknown value is refused with an error naming the file and field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "sas/core/check.h"
#include "sas/roll_advisor/durable_state.h"
#include "service_state.pb.h"

namespace {

namespace fs = std::filesystem;
using namespace sas::roll_advisor;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr TimeNs kStamp = 1'797'163'200'000'000'000LL;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sas_durable_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

DurableState full_state() {
  DurableState state;
  state.saved_ns = kStamp + 5;
  NavState nav;
  nav.stamp_ns = kStamp;
  nav.receive_ns = kStamp + 1;
  nav.source = "gyro";
  nav.heading_rad = 1.25;
  nav.speed_through_water_m_s = 6.1;
  nav.speed_over_ground_m_s = kNaN;
  nav.course_over_ground_rad = kNaN;
  nav.roll_rad = 0.05;
  nav.pitch_rad = kNaN;
  state.nav = nav;
  WaveSpectrum spectrum;
  spectrum.stamp_ns = kStamp - 60;
  spectrum.source_name = "wamos";
  spectrum.source = WaveSource::kForecast;
  spectrum.type = SpectrumType::kBinned;
  spectrum.window_start_ns = kStamp - 180;
  spectrum.window_end_ns = kStamp - 60;
  spectrum.partitions.push_back({WavePartitionKind::kSwell, 6.0, 13.0, 0.3, 2.0, 3.3});
  spectrum.partitions.push_back({WavePartitionKind::kWindSea, 2.0, 7.0, 1.3, 0.0, kNaN});
  spectrum.binned = BinnedSpectrum{{0.4, 0.5}, {0.0, 1.0, 2.0}, {1, 2, 3, 4, 5, 6}};
  state.spectrum = spectrum;
  LoadingCondition loading;
  loading.stamp_ns = kStamp - 3600;
  loading.name = "LC2";
  loading.source = "loadicator";
  loading.displacement_kg = 7.6e7;
  loading.gm_m = 0.987;
  loading.kg_m = kNaN;
  loading.draught_fore_m = 11.9;
  loading.draught_aft_m = 12.3;
  loading.measured_roll_period_s = 30.5;
  state.loading = loading;
  Alert alert;
  alert.id = 3001;
  alert.instance = 1;
  alert.stamp_ns = kStamp;
  alert.priority = AlertPriority::kAlarm;
  alert.category = AlertCategory::kA;
  alert.state = AlertState::kActiveSilenced;
  alert.origin = AlertOrigin::kRoll;
  alert.revision = 7;
  alert.escalation_count = 1;
  alert.last_change_ns = kStamp - 10;
  alert.source = "SAS-PRR";
  alert.text = "Parametric roll p95 28 deg";
  state.alerts.push_back(alert);
  alert.id = 9001;
  alert.instance = 2;
  alert.state = AlertState::kActiveAcknowledged;
  alert.origin = AlertOrigin::kSystem;
  alert.category = AlertCategory::kB;
  state.alerts.push_back(alert);
  return state;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(DurableStateFile, EveryFieldSurvivesAWriteAndARead) {
  const fs::path file = temp_file("full.state");
  const DurableState written = full_state();
  write_durable_state(file, written);
  const std::optional<DurableState> read = read_durable_state(file);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->saved_ns, written.saved_ns);
  ASSERT_TRUE(read->nav && read->spectrum && read->loading);
  const NavState& nav = *read->nav;
  EXPECT_EQ(nav.stamp_ns, kStamp);
  EXPECT_EQ(nav.receive_ns, kStamp + 1);
  EXPECT_EQ(nav.source, "gyro");
  EXPECT_EQ(nav.heading_rad, 1.25);
  EXPECT_EQ(nav.speed_through_water_m_s, 6.1);
  EXPECT_TRUE(std::isnan(nav.speed_over_ground_m_s));
  EXPECT_TRUE(std::isnan(nav.pitch_rad));
  EXPECT_EQ(nav.roll_rad, 0.05);
  const WaveSpectrum& spectrum = *read->spectrum;
  EXPECT_EQ(spectrum.source, WaveSource::kForecast);
  EXPECT_EQ(spectrum.type, SpectrumType::kBinned);
  EXPECT_EQ(spectrum.window_start_ns, kStamp - 180);
  ASSERT_EQ(spectrum.partitions.size(), 2U);
  EXPECT_EQ(spectrum.partitions[0].kind, WavePartitionKind::kSwell);
  EXPECT_EQ(spectrum.partitions[0].jonswap_gamma, 3.3);
  EXPECT_EQ(spectrum.partitions[1].kind, WavePartitionKind::kWindSea);
  EXPECT_TRUE(std::isnan(spectrum.partitions[1].jonswap_gamma));
  ASSERT_TRUE(spectrum.binned.has_value());
  EXPECT_EQ(spectrum.binned->directions_from_rad.size(), 3U);
  EXPECT_EQ(spectrum.binned->density_m2_s_rad2.back(), 6.0);
  const LoadingCondition& loading = *read->loading;
  EXPECT_EQ(loading.name, "LC2");
  EXPECT_EQ(loading.gm_m, 0.987);
  EXPECT_TRUE(same(loading.kg_m, kNaN));
  EXPECT_EQ(loading.measured_roll_period_s, 30.5);
  ASSERT_EQ(read->alerts.size(), 2U);
  const Alert& roll = read->alerts[0];
  EXPECT_EQ(roll.id, 3001U);
  EXPECT_EQ(roll.priority, AlertPriority::kAlarm);
  EXPECT_EQ(roll.state, AlertState::kActiveSilenced);
  EXPECT_EQ(roll.origin, AlertOrigin::kRoll);
  EXPECT_EQ(roll.revision, 7U);
  EXPECT_EQ(roll.escalation_count, 1U);
  EXPECT_EQ(roll.last_change_ns, kStamp - 10);
  EXPECT_EQ(roll.text, "Parametric roll p95 28 deg");
  EXPECT_EQ(read->alerts[1].state, AlertState::kActiveAcknowledged);
  EXPECT_EQ(read->alerts[1].origin, AlertOrigin::kSystem);
  // Small: a few hundred bytes for a full state.
  EXPECT_LT(fs::file_size(file), 1000U);
}

TEST(DurableStateFile, WritesReplaceTheFileAndLeaveNoTemporary) {
  const fs::path file = temp_file("replace.state");
  DurableState state = full_state();
  write_durable_state(file, state);
  state.nav.reset();
  state.alerts.clear();
  write_durable_state(file, state);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  const std::optional<DurableState> read = read_durable_state(file);
  ASSERT_TRUE(read.has_value());
  EXPECT_FALSE(read->nav.has_value());
  EXPECT_TRUE(read->spectrum.has_value());
  EXPECT_TRUE(read->alerts.empty());
  EXPECT_FALSE(read_durable_state(temp_file("absent.state")).has_value());
  // A folder that does not exist: an error naming the file.
  try {
    write_durable_state(temp_file("no_such_folder") / "x" / "state", state);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("durable state: cannot create"), std::string::npos)
        << error.what();
  }
}

std::string error_of(const fs::path& file) {
  try {
    read_durable_state(file);
  } catch (const sas::InputError& error) {
    return error.what();
  }
  return "";
}

TEST(DurableStateFile, CorruptOrForeignFilesAreRefusedNamingTheFileAndField) {
  const fs::path garbage = temp_file("garbage.state");
  std::ofstream(garbage, std::ios::binary) << "\xff\xff\xff\xff not a protobuf";
  EXPECT_NE(error_of(garbage).find(garbage.string() + ": not a RollAdvisorState"),
            std::string::npos)
      << error_of(garbage);

  sas::state::v1::RollAdvisorState message;
  message.set_schema_version(2);
  const fs::path future = temp_file("future.state");
  std::ofstream(future, std::ios::binary) << message.SerializeAsString();
  EXPECT_NE(error_of(future).find("schema_version 2 is not supported (expected 1)"),
            std::string::npos)
      << error_of(future);

  message.set_schema_version(1);
  auto* alert = message.add_alerts();
  alert->set_id(9001);
  alert->set_last_change_utc_ns(kStamp);
  alert->set_state(static_cast<sas::state::v1::AlertRecord::State>(9));
  const fs::path unknown = temp_file("unknown.state");
  std::ofstream(unknown, std::ios::binary) << message.SerializeAsString();
  EXPECT_NE(error_of(unknown).find("alerts.state: unknown value 9"), std::string::npos)
      << error_of(unknown);

  message.clear_alerts();
  message.mutable_nav()->set_stamp_utc_ns(0);
  const fs::path unstamped = temp_file("unstamped.state");
  std::ofstream(unstamped, std::ios::binary) << message.SerializeAsString();
  EXPECT_NE(error_of(unstamped).find("nav.stamp_utc_ns must be > 0 ns, got 0"), std::string::npos)
      << error_of(unstamped);
}

// Issue 25 (5): one flipped bit that still parses (the swell's Hs 6 -> 2 m: bit 4 of the
// double's seventh byte, 0x18 -> 0x08) is found by the file's CRC-32 and refused, naming the
// file; a record angle no service writes (heading 100 rad) is refused naming the field.
TEST(DurableStateFile, AFlippedBitOrAnImpossibleAngleIsRefused) {
  const fs::path file = temp_file("flipped.state");
  write_durable_state(file, full_state());
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string six("\x00\x00\x00\x00\x00\x00\x18\x40", 8);  // 6.0, little-endian
  const std::size_t at = bytes.find(six);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 6] = '\x08';  // 2.0
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  sas::state::v1::RollAdvisorState parsed;
  ASSERT_TRUE(parsed.ParseFromString(bytes));  // it still parses: only the checksum tells
  EXPECT_NE(error_of(file).find(file.string() + ": checksum_crc32 "), std::string::npos)
      << error_of(file);
  EXPECT_NE(error_of(file).find("(the file is corrupt)"), std::string::npos);

  DurableState impossible = full_state();
  impossible.nav->heading_rad = 100.0;
  write_durable_state(file, impossible);
  EXPECT_NE(error_of(file).find("nav.heading_rad must be in [0, 2 pi) rad, got 100"),
            std::string::npos)
      << error_of(file);
  impossible.nav->heading_rad = kNaN;
  write_durable_state(file, impossible);
  EXPECT_NE(error_of(file).find("nav.heading_rad must be in [0, 2 pi) rad, got nan"),
            std::string::npos)
      << error_of(file);
}

}  // namespace
