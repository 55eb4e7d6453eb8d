// Valid input samples built from a few numbers, as the CSV replay and the voyage generator make
// them. Angles true, clockwise from north; the wave direction is where waves come from.
#pragma once

#include <cstdint>
#include <string>

#include "loading_condition.h"
#include "nav_state.h"
#include "wave_spectrum.h"

namespace sas::voyage_tools {

/// Nav state at `stamp_ns` (also the receive time): heading and speed through water valid,
/// over ground, roll and pitch not given (NaN, invalid).
sas::dds::NavStateV1 make_nav(std::uint64_t stamp_ns, double heading_deg, double speed_kn,
                              const std::string& source);

/// A sea state of one JONSWAP wind-sea partition at `stamp_ns`, measured over
/// [stamp_ns - window_s, stamp_ns]; `spreading_exponent` 0 = long-crested.
struct SeaState {
  double hs_m = 0.0;
  double tp_s = 0.0;
  double direction_from_deg = 0.0;
  double jonswap_gamma = 3.3;
  double spreading_exponent = 0.0;
};
sas::dds::WaveSpectrumV1 make_spectrum(std::uint64_t stamp_ns, const SeaState& sea,
                                       sas::dds::WaveSourceV1 source_kind,
                                       const std::string& source, double window_s);

}  // namespace sas::voyage_tools
