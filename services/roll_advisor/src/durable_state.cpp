#include "sas/roll_advisor/durable_state.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "sas/core/check.h"
#include "sas/core/units.h"
#include "service_state.pb.h"

namespace sas::roll_advisor {

namespace fs = std::filesystem;
namespace state_pb = sas::state::v1;

namespace {

// --- to the records -------------------------------------------------------------------------

void to_record(const NavState& nav, state_pb::NavStateRecord& out) {
  out.set_stamp_utc_ns(nav.stamp_ns);
  out.set_receive_utc_ns(nav.receive_ns);
  out.set_source(nav.source);
  out.set_heading_rad(nav.heading_rad);
  out.set_speed_through_water_m_s(nav.speed_through_water_m_s);
  out.set_speed_over_ground_m_s(nav.speed_over_ground_m_s);
  out.set_course_over_ground_rad(nav.course_over_ground_rad);
  out.set_roll_rad(nav.roll_rad);
  out.set_pitch_rad(nav.pitch_rad);
}

void to_record(const WaveSpectrum& spectrum, state_pb::WaveSpectrumRecord& out) {
  out.set_stamp_utc_ns(spectrum.stamp_ns);
  out.set_receive_utc_ns(spectrum.receive_ns);
  out.set_source_name(spectrum.source_name);
  out.set_source(static_cast<state_pb::WaveSpectrumRecord::Source>(spectrum.source));
  out.set_type(static_cast<state_pb::WaveSpectrumRecord::Type>(spectrum.type));
  out.set_window_start_utc_ns(spectrum.window_start_ns);
  out.set_window_end_utc_ns(spectrum.window_end_ns);
  for (const WavePartition& partition : spectrum.partitions) {
    state_pb::WavePartitionRecord& record = *out.add_partitions();
    record.set_kind(static_cast<state_pb::WavePartitionRecord::Kind>(partition.kind));
    record.set_hs_m(partition.hs_m);
    record.set_tp_s(partition.tp_s);
    record.set_mean_direction_from_rad(partition.mean_direction_from_rad);
    record.set_spreading_exponent(partition.spreading_exponent);
    record.set_jonswap_gamma(partition.jonswap_gamma);
  }
  out.set_has_binned(spectrum.binned.has_value());
  if (spectrum.binned) {
    for (double value : spectrum.binned->frequencies_rad_s) out.add_frequencies_rad_s(value);
    for (double value : spectrum.binned->directions_from_rad) out.add_directions_from_rad(value);
    for (double value : spectrum.binned->density_m2_s_rad2) out.add_density_m2_s_rad2(value);
  }
}

void to_record(const LoadingCondition& loading, state_pb::LoadingRecord& out) {
  out.set_stamp_utc_ns(loading.stamp_ns);
  out.set_name(loading.name);
  out.set_source(loading.source);
  out.set_displacement_kg(loading.displacement_kg);
  out.set_gm_m(loading.gm_m);
  out.set_kg_m(loading.kg_m);
  out.set_draught_fore_m(loading.draught_fore_m);
  out.set_draught_aft_m(loading.draught_aft_m);
  out.set_measured_roll_period_s(loading.measured_roll_period_s);
}

void to_record(const Alert& alert, state_pb::AlertRecord& out) {
  out.set_id(alert.id);
  out.set_instance(alert.instance);
  out.set_stamp_utc_ns(alert.stamp_ns);
  out.set_priority(static_cast<state_pb::AlertRecord::Priority>(alert.priority));
  out.set_category(static_cast<state_pb::AlertRecord::Category>(alert.category));
  out.set_state(static_cast<state_pb::AlertRecord::State>(alert.state));
  out.set_origin(static_cast<state_pb::AlertRecord::Origin>(alert.origin));
  out.set_revision(alert.revision);
  out.set_escalation_count(alert.escalation_count);
  out.set_last_change_utc_ns(alert.last_change_ns);
  out.set_source(alert.source);
  out.set_text(alert.text);
}

void to_record(const AlertLogicState& logic, state_pb::AlertLogicRecord& out) {
  for (const ManagedAlert& managed : logic.alerts) {
    state_pb::ManagedAlertRecord& record = *out.add_alerts();
    to_record(managed.alert, *record.mutable_alert());
    record.set_unacknowledged_since_utc_ns(managed.unacknowledged_since_ns);
    record.set_silenced(managed.silenced_until_ns.has_value());
    record.set_silenced_until_utc_ns(managed.silenced_until_ns.value_or(0));
  }
  out.set_roll_alert_hold(
      static_cast<state_pb::AlertLogicRecord::RollAlertHold>(logic.roll_alert_hold));
  out.set_roll_clear_assessments(static_cast<std::uint32_t>(logic.roll_clear_assessments));
}

// --- from the records -----------------------------------------------------------------------

// An enum value the reader knows (proto3 keeps unknown values).
template <typename Enum>
Enum checked_enum(const std::string& origin, const char* field, int value, bool (*is_valid)(int)) {
  SAS_THROW_UNLESS(is_valid(value), origin, ": ", field, ": unknown value ", value);
  return static_cast<Enum>(value);
}

// An angle of a record, as the service keeps it: in [0, 2 pi) (NaN only where `may_be_nan`).
// A live sample's angle is wrapped on receipt, so anything else was not written by the service.
void check_angle(const std::string& origin, const char* field, double angle, bool may_be_nan) {
  if (may_be_nan && std::isnan(angle)) return;
  SAS_THROW_UNLESS(std::isfinite(angle) && angle >= 0.0 && angle < 2.0 * kPi, origin, ": ", field,
                   " must be in [0, 2 pi) rad, got ", angle);
}

std::uint32_t crc32_of(const std::string& bytes) {
  return static_cast<std::uint32_t>(::crc32(::crc32(0L, Z_NULL, 0),
                                            reinterpret_cast<const Bytef*>(bytes.data()),
                                            static_cast<uInt>(bytes.size())));
}

void check_stamp(const std::string& origin, const char* field, std::int64_t stamp) {
  SAS_THROW_UNLESS(stamp > 0, origin, ": ", field, " must be > 0 ns, got ", stamp);
}

NavState from_record(const std::string& origin, const state_pb::NavStateRecord& in) {
  check_stamp(origin, "nav.stamp_utc_ns", in.stamp_utc_ns());
  NavState nav;
  nav.stamp_ns = in.stamp_utc_ns();
  nav.receive_ns = in.receive_utc_ns();
  nav.source = in.source();
  check_angle(origin, "nav.heading_rad", in.heading_rad(), false);
  check_angle(origin, "nav.course_over_ground_rad", in.course_over_ground_rad(), true);
  nav.heading_rad = in.heading_rad();
  nav.speed_through_water_m_s = in.speed_through_water_m_s();
  nav.speed_over_ground_m_s = in.speed_over_ground_m_s();
  nav.course_over_ground_rad = in.course_over_ground_rad();
  nav.roll_rad = in.roll_rad();
  nav.pitch_rad = in.pitch_rad();
  return nav;
}

WaveSpectrum from_record(const std::string& origin, const state_pb::WaveSpectrumRecord& in) {
  check_stamp(origin, "spectrum.stamp_utc_ns", in.stamp_utc_ns());
  WaveSpectrum spectrum;
  spectrum.stamp_ns = in.stamp_utc_ns();
  spectrum.receive_ns = in.receive_utc_ns();
  spectrum.source_name = in.source_name();
  spectrum.source = checked_enum<WaveSource>(origin, "spectrum.source", in.source(),
                                             state_pb::WaveSpectrumRecord::Source_IsValid);
  spectrum.type = checked_enum<SpectrumType>(origin, "spectrum.type", in.type(),
                                             state_pb::WaveSpectrumRecord::Type_IsValid);
  spectrum.window_start_ns = in.window_start_utc_ns();
  spectrum.window_end_ns = in.window_end_utc_ns();
  for (const state_pb::WavePartitionRecord& record : in.partitions()) {
    WavePartition partition;
    partition.kind =
        checked_enum<WavePartitionKind>(origin, "spectrum.partitions.kind", record.kind(),
                                        state_pb::WavePartitionRecord::Kind_IsValid);
    partition.hs_m = record.hs_m();
    partition.tp_s = record.tp_s();
    check_angle(origin, "spectrum.partitions.mean_direction_from_rad",
                record.mean_direction_from_rad(), false);
    partition.mean_direction_from_rad = record.mean_direction_from_rad();
    partition.spreading_exponent = record.spreading_exponent();
    partition.jonswap_gamma = record.jonswap_gamma();
    spectrum.partitions.push_back(partition);
  }
  if (in.has_binned()) {
    BinnedSpectrum binned;
    binned.frequencies_rad_s.assign(in.frequencies_rad_s().begin(), in.frequencies_rad_s().end());
    binned.directions_from_rad.assign(in.directions_from_rad().begin(),
                                      in.directions_from_rad().end());
    binned.density_m2_s_rad2.assign(in.density_m2_s_rad2().begin(), in.density_m2_s_rad2().end());
    SAS_THROW_UNLESS(binned.density_m2_s_rad2.size() ==
                         binned.frequencies_rad_s.size() * binned.directions_from_rad.size(),
                     origin, ": spectrum.density_m2_s_rad2 has ", binned.density_m2_s_rad2.size(),
                     " values, expected frequencies x directions = ",
                     binned.frequencies_rad_s.size() * binned.directions_from_rad.size());
    spectrum.binned = std::move(binned);
  }
  return spectrum;
}

LoadingCondition from_record(const std::string& origin, const state_pb::LoadingRecord& in) {
  check_stamp(origin, "loading.stamp_utc_ns", in.stamp_utc_ns());
  LoadingCondition loading;
  loading.stamp_ns = in.stamp_utc_ns();
  loading.name = in.name();
  loading.source = in.source();
  loading.displacement_kg = in.displacement_kg();
  loading.gm_m = in.gm_m();
  loading.kg_m = in.kg_m();
  loading.draught_fore_m = in.draught_fore_m();
  loading.draught_aft_m = in.draught_aft_m();
  loading.measured_roll_period_s = in.measured_roll_period_s();
  return loading;
}

Alert from_record(const std::string& origin, const state_pb::AlertRecord& in) {
  Alert alert;
  alert.id = in.id();
  alert.instance = in.instance();
  SAS_THROW_UNLESS(alert.id > 0, origin, ": alerts.id must be > 0, got ", alert.id);
  alert.stamp_ns = in.stamp_utc_ns();
  alert.priority = checked_enum<AlertPriority>(origin, "alerts.priority", in.priority(),
                                               state_pb::AlertRecord::Priority_IsValid);
  alert.category = checked_enum<AlertCategory>(origin, "alerts.category", in.category(),
                                               state_pb::AlertRecord::Category_IsValid);
  alert.state = checked_enum<AlertState>(origin, "alerts.state", in.state(),
                                         state_pb::AlertRecord::State_IsValid);
  alert.origin = checked_enum<AlertOrigin>(origin, "alerts.origin", in.origin(),
                                           state_pb::AlertRecord::Origin_IsValid);
  alert.revision = in.revision();
  alert.escalation_count = in.escalation_count();
  alert.last_change_ns = in.last_change_utc_ns();
  check_stamp(origin, "alerts.last_change_utc_ns", alert.last_change_ns);
  alert.source = in.source();
  alert.text = in.text();
  return alert;
}

AlertLogicState from_record(const std::string& origin, const state_pb::AlertLogicRecord& in) {
  AlertLogicState logic;
  for (const state_pb::ManagedAlertRecord& record : in.alerts()) {
    SAS_THROW_UNLESS(record.has_alert(), origin, ": alert_logic.alerts.alert is missing");
    ManagedAlert managed;
    managed.alert = from_record(origin, record.alert());
    managed.unacknowledged_since_ns = record.unacknowledged_since_utc_ns();
    SAS_THROW_UNLESS(managed.unacknowledged_since_ns >= 0, origin,
                     ": alert_logic.alerts.unacknowledged_since_utc_ns must be >= 0, got ",
                     managed.unacknowledged_since_ns);
    if (record.silenced()) managed.silenced_until_ns = record.silenced_until_utc_ns();
    logic.alerts.push_back(std::move(managed));
  }
  logic.roll_alert_hold =
      checked_enum<RollAlertHold>(origin, "alert_logic.roll_alert_hold", in.roll_alert_hold(),
                                  state_pb::AlertLogicRecord::RollAlertHold_IsValid);
  SAS_THROW_UNLESS(in.roll_clear_assessments() <= 1000, origin,
                   ": alert_logic.roll_clear_assessments must be <= 1000, got ",
                   in.roll_clear_assessments());
  logic.roll_clear_assessments = static_cast<int>(in.roll_clear_assessments());
  return logic;
}

[[noreturn]] void fail_io(const std::string& what, const fs::path& file) {
  throw std::runtime_error("durable state: " + what + " \"" + file.string() +
                           "\": " + std::strerror(errno));
}

// Writes all of `bytes` to a new file and flushes it to the disk.
void write_synced(const fs::path& file, const std::string& bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_io("cannot create", file);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      fail_io("cannot write", file);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail_io("cannot sync", file);
  }
  if (::close(fd) != 0) fail_io("cannot close", file);
}

}  // namespace

void write_durable_state(const fs::path& file, const DurableState& state) {
  state_pb::RollAdvisorState message;
  message.set_schema_version(kDurableStateSchemaVersion);
  message.set_saved_utc_ns(state.saved_ns);
  if (state.nav) to_record(*state.nav, *message.mutable_nav());
  if (state.spectrum) to_record(*state.spectrum, *message.mutable_spectrum());
  if (state.loading) to_record(*state.loading, *message.mutable_loading());
  for (const Alert& alert : state.alerts) to_record(alert, *message.add_alerts());
  if (state.alert_logic) to_record(*state.alert_logic, *message.mutable_alert_logic());
  message.set_evaluation_ids_reserved(state.evaluation_ids_reserved);
  message.set_assessment_ids_reserved(state.assessment_ids_reserved);
  std::string bytes;
  if (!message.SerializeToString(&bytes)) {
    throw std::runtime_error("durable state: cannot serialise the state for " + file.string());
  }
  message.set_checksum_crc32(crc32_of(bytes));
  bytes.clear();
  if (!message.SerializeToString(&bytes)) {
    throw std::runtime_error("durable state: cannot serialise the state for " + file.string());
  }
  // Same folder, so the rename is atomic; the folder is synced so the rename survives a crash.
  const fs::path temporary = file.string() + ".tmp";
  write_synced(temporary, bytes);
  if (::rename(temporary.c_str(), file.c_str()) != 0) fail_io("cannot rename to", file);
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const int dir_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

std::optional<DurableState> read_durable_state(const fs::path& file) {
  std::error_code error;
  if (!fs::exists(file, error)) return std::nullopt;
  const std::string origin = "durable state " + file.string();
  std::ifstream in(file, std::ios::binary);
  SAS_THROW_UNLESS(in.good(), origin, ": cannot read the file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  state_pb::RollAdvisorState message;
  SAS_THROW_UNLESS(message.ParseFromString(bytes), origin, ": not a RollAdvisorState (",
                   bytes.size(), " bytes do not parse)");
  SAS_THROW_UNLESS(message.has_schema_version(), origin, ": schema_version is missing");
  SAS_THROW_UNLESS(message.schema_version() == kDurableStateSchemaVersion, origin,
                   ": schema_version ", message.schema_version(), " is not supported (expected ",
                   kDurableStateSchemaVersion, ")");
  if (message.has_checksum_crc32()) {
    state_pb::RollAdvisorState unsummed = message;
    unsummed.clear_checksum_crc32();
    const std::uint32_t crc = crc32_of(unsummed.SerializeAsString());
    SAS_THROW_UNLESS(crc == message.checksum_crc32(), origin, ": checksum_crc32 ",
                     message.checksum_crc32(), " does not match the content's ", crc,
                     " (the file is corrupt)");
  }
  DurableState state;
  state.saved_ns = message.saved_utc_ns();
  if (message.has_nav()) state.nav = from_record(origin, message.nav());
  if (message.has_spectrum()) state.spectrum = from_record(origin, message.spectrum());
  if (message.has_loading()) state.loading = from_record(origin, message.loading());
  for (const state_pb::AlertRecord& record : message.alerts()) {
    state.alerts.push_back(from_record(origin, record));
  }
  if (message.has_alert_logic()) state.alert_logic = from_record(origin, message.alert_logic());
  state.evaluation_ids_reserved = message.evaluation_ids_reserved();
  state.assessment_ids_reserved = message.assessment_ids_reserved();
  return state;
}

}  // namespace sas::roll_advisor
