// Merges heading and speed sentences from several sensors into one navigation state, the way
// the gateway publishes it. Pure logic: time is an argument (receive times, UTC ns).
//
// Per quantity (heading; speed through water; speed and course over ground) each source (the
// sentence address, e.g. "HEHDT", "GPTHS") keeps its latest reading and its validity from the
// sentence's status: HDT valid when the heading is given, THS only in mode A, VTG in modes A, D,
// P (or without a mode field), VBW with water status A and a longitudinal water speed >= 0
// (astern is not a speed NavStateV1 can carry), VHW when the speed is given and >= 0. VHW's
// heading and VBW's ground speeds are not used (no course; the heading sensors say it first).
// A source is fresh while its latest sentence is at most `stale_after_s` old. The merged
// quantity is the newest fresh valid reading; if no fresh reading is valid but one is fresh,
// the quantity is invalid (the sensor says so); if none is fresh, it is invalid and stale.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "sas/nmea/decode.h"

namespace sas::nmea {

/// Absolute time, UTC [ns since 1970].
using TimeNs = std::int64_t;

struct NavMergerSettings {
  double stale_after_s = 1.0;  ///< a source silent for longer is no longer used [s], > 0
};

struct MergedNav {
  TimeNs stamp_ns = 0;  ///< receive time of the newest reading used
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  ///< true [rad], [0, 2 pi)
  bool heading_valid = false;
  double speed_through_water_m_s = std::numeric_limits<double>::quiet_NaN();  ///< >= 0
  bool speed_through_water_valid = false;
  double speed_over_ground_m_s = std::numeric_limits<double>::quiet_NaN();
  double course_over_ground_rad = std::numeric_limits<double>::quiet_NaN();  ///< true [rad]
  bool over_ground_valid = false;
  /// The sources used, '+'-separated in the order heading, through water, over ground
  /// ("HEHDT+VWVBW+GPVTG"); a fresh source that reports invalid is listed too.
  std::string source;
};

class NavMerger {
 public:
  /// Throws sas::InputError if stale_after_s is not > 0.
  explicit NavMerger(NavMergerSettings settings = {});

  /// Takes a decoded sentence from `source` received at `receive_ns`. Returns false (and
  /// changes nothing) for a sentence that carries no navigation (PWAM).
  bool add(const Decoded& sentence, const std::string& source, TimeNs receive_ns);

  /// True when a navigation sentence arrived since the last take().
  bool has_news() const { return news_; }

  /// The merged state at `now`; nullopt when every source is stale. Clears has_news().
  std::optional<MergedNav> take(TimeNs now);

 private:
  struct Reading {
    double a = 0.0;  // heading, or speed
    double b = 0.0;  // course (over ground)
    bool valid = false;
    TimeNs time = 0;
  };
  using Sources = std::map<std::string, Reading>;
  // At most this many sources per quantity: a stream of made-up talkers cannot grow memory.
  static constexpr std::size_t kMaxSources = 16;

  void put(Sources& sources, const std::string& source, Reading reading);
  // The newest fresh valid reading, else the newest fresh one; null if none is fresh.
  const Sources::value_type* pick(const Sources& sources, TimeNs now) const;

  NavMergerSettings settings_;
  Sources heading_;
  Sources through_water_;
  Sources over_ground_;
  bool news_ = false;
};

}  // namespace sas::nmea
