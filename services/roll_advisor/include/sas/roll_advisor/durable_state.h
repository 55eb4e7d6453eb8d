// The roll advisor's durable state: the last valid inputs and the alerts that are not normal,
// kept in a small binary protobuf file (idl/service_state.proto) so that a service killed
// mid-voyage comes back with them. Writes are atomic (a temporary file in the same folder,
// fsync, rename, fsync of the folder): a reader sees the old or the new state, never half.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "sas/roll_advisor/alert_logic_state.h"
#include "sas/roll_advisor/clock.h"
#include "sas/roll_advisor/inputs.h"
#include "sas/roll_advisor/outputs.h"

namespace sas::roll_advisor {

inline constexpr unsigned kDurableStateSchemaVersion = 1;

struct DurableState {
  TimeNs saved_ns = 0;  // UTC, when written
  std::optional<NavState> nav;
  std::optional<WaveSpectrum> spectrum;
  std::optional<LoadingCondition> loading;
  std::vector<Alert> alerts;                   // not normal, in the order first raised
  std::optional<AlertLogicState> alert_logic;  // the alert logic exactly, when it has one
  /// Every risk number issued (RollRiskV1's and V2's) is below these; 0 = none (older file).
  std::uint64_t evaluation_ids_reserved = 0;
  std::uint64_t assessment_ids_reserved = 0;
};

/// Writes `state` to `file` atomically. Throws std::runtime_error naming the file and the
/// system error.
void write_durable_state(const std::filesystem::path& file, const DurableState& state);

/// Reads `file`; std::nullopt when it does not exist. Throws sas::InputError naming the file
/// when it cannot be read, does not parse, has another schema version or an invalid record
/// (no stamp, an unknown enum value).
std::optional<DurableState> read_durable_state(const std::filesystem::path& file);

}  // namespace sas::roll_advisor
