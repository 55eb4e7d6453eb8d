// Topic names of the project (shared/docs/interfaces.md). The `rt/` prefix is what ROS 2 tools
// expect; the version is in the type name (NavStateV1, ...).
#pragma once

namespace sas::dds_common {

inline constexpr const char* kNavStateTopic = "rt/nav/state";
/// The motion sensor's attitude at its own rate (idl/attitude.idl).
inline constexpr const char* kAttitudeTopic = "rt/nav/attitude";
inline constexpr const char* kWaveSpectrumTopic = "rt/env/wave_spectrum";
inline constexpr const char* kLoadingTopic = "rt/ship/loading";
inline constexpr const char* kRollRiskTopic = "rt/prr/risk";
/// RollRiskV2 (idl/roll_risk.idl): every stage of an evaluation, with the alert's rule.
inline constexpr const char* kRollRiskV2Topic = "rt/prr/risk_v2";
inline constexpr const char* kPolarTopic = "rt/prr/polar";
/// PolarLookupV2 (idl/polar_lookup.idl): the lookup and why its database cells are flagged.
inline constexpr const char* kPolarV2Topic = "rt/prr/polar_v2";
/// Parametric roll detected in the measured motions (idl/parametric_roll_detection.idl).
inline constexpr const char* kDetectionTopic = "rt/prr/detection";
inline constexpr const char* kAlertTopic = "rt/bam/alerts";
inline constexpr const char* kAlertCommandTopic = "rt/bam/alert_commands";
inline constexpr const char* kHealthTopic = "rt/sys/health";
/// Simulated time (idl/sim_clock.idl): the replay and the HIL rig drive the service's clock.
inline constexpr const char* kSimClockTopic = "rt/sys/clock";

}  // namespace sas::dds_common
