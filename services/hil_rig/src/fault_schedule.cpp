#include "sas/hil_rig/fault_schedule.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "sas/core/check.h"

namespace sas::hil_rig {

namespace {

// The default set a soak cycles through (sources without attitude have them all).
constexpr FaultKind kKinds[] = {FaultKind::kStaleRadar, FaultKind::kInvalidHeading,
                                FaultKind::kDuplicateMessages, FaultKind::kOutOfOrderMessages,
                                FaultKind::kPublisherRestart};
constexpr FaultKind kAllKinds[] = {FaultKind::kStaleRadar,        FaultKind::kInvalidHeading,
                                   FaultKind::kDuplicateMessages, FaultKind::kOutOfOrderMessages,
                                   FaultKind::kPublisherRestart,  FaultKind::kFrozenAttitude,
                                   FaultKind::kAttitudeSpike,     FaultKind::kRollDrift};

// A whole-string finite number, or an error naming the field.
double number(const std::string& text, const std::string& what, const char* field) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  SAS_THROW_UNLESS(
      !text.empty() && end == text.c_str() + text.size() && errno == 0 && std::isfinite(value),
      what, ": ", field, " must be a number of seconds, got \"", text, "\"");
  return value;
}

Fault make_fault(FaultKind kind, double start_s, double duration_s, const std::string& what) {
  SAS_THROW_UNLESS(start_s >= 0.0, what, ": start must be >= 0 s, got ", start_s);
  SAS_THROW_UNLESS(duration_s > 0.0, what, ": duration must be > 0 s, got ", duration_s);
  return Fault{kind, start_s, duration_s};
}

}  // namespace

const char* fault_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::kStaleRadar:
      return "stale-radar";
    case FaultKind::kInvalidHeading:
      return "invalid-heading";
    case FaultKind::kDuplicateMessages:
      return "duplicate";
    case FaultKind::kOutOfOrderMessages:
      return "out-of-order";
    case FaultKind::kPublisherRestart:
      return "publisher-restart";
    case FaultKind::kFrozenAttitude:
      return "frozen-attitude";
    case FaultKind::kAttitudeSpike:
      return "attitude-spike";
    case FaultKind::kRollDrift:
      return "roll-drift";
  }
  return "?";
}

FaultKind parse_fault_kind(const std::string& name, const std::string& what) {
  std::string known;
  for (FaultKind kind : kAllKinds) {
    if (name == fault_name(kind)) return kind;
    known += known.empty() ? "" : ", ";
    known += fault_name(kind);
  }
  throw sas::InputError(
      sas::detail::concat(what, ": unknown fault \"", name, "\" (known: ", known, ")"));
}

double default_duration_s(FaultKind kind) {
  if (kind == FaultKind::kRollDrift) return 10.0;
  return kind == FaultKind::kPublisherRestart ? 2.0 : 1.0;
}

Fault parse_fault(const std::string& text, const std::string& what) {
  const std::string where = what + " \"" + text + "\"";
  const std::size_t at = text.find('@');
  SAS_THROW_UNLESS(at != std::string::npos, where, ": expected KIND@START_S[+DURATION_S]");
  const FaultKind kind = parse_fault_kind(text.substr(0, at), where);
  const std::string times = text.substr(at + 1);
  const std::size_t plus = times.find('+');
  const double start_s = number(times.substr(0, plus), where, "start");
  const double duration_s = plus == std::string::npos
                                ? default_duration_s(kind)
                                : number(times.substr(plus + 1), where, "duration");
  return make_fault(kind, start_s, duration_s, where);
}

std::vector<Fault> read_fault_file(const std::filesystem::path& path) {
  std::ifstream file(path);
  SAS_THROW_UNLESS(file.good(), path.string(), ": cannot open the fault schedule");
  std::vector<Fault> faults;
  std::string line;
  for (int number_of_line = 1; std::getline(file, line); ++number_of_line) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string kind, start, duration, extra;
    if (!(fields >> kind)) continue;  // blank or comment
    const std::string where = sas::detail::concat(path.string(), ":", number_of_line);
    SAS_THROW_UNLESS(static_cast<bool>(fields >> start), where,
                     ": expected \"KIND START_S [DURATION_S]\", got \"", line, "\"");
    fields >> duration;
    SAS_THROW_UNLESS(!(fields >> extra), where, ": unexpected \"", extra, "\" after the duration");
    const FaultKind parsed = parse_fault_kind(kind, where);
    faults.push_back(make_fault(
        parsed, number(start, where, "start"),
        duration.empty() ? default_duration_s(parsed) : number(duration, where, "duration"),
        where));
  }
  return faults;
}

std::vector<Fault> cycled_faults(double run_s, double every_s, double stale_radar_s) {
  SAS_THROW_UNLESS(std::isfinite(stale_radar_s) && stale_radar_s > 0.0,
                   "hil: --stale-radar-s must be > 0 s, got ", stale_radar_s);
  const double longest_s =
      std::max(stale_radar_s, default_duration_s(FaultKind::kPublisherRestart));
  SAS_THROW_UNLESS(std::isfinite(every_s) && every_s > longest_s, "hil: --fault-every-s must be > ",
                   longest_s, " s (the longest fault), got ", every_s);
  std::vector<Fault> faults;
  for (std::size_t i = 0;; ++i) {
    const FaultKind kind = kKinds[i % std::size(kKinds)];
    const double start_s = (static_cast<double>(i) + 0.5) * every_s;
    const double duration_s =
        kind == FaultKind::kStaleRadar ? stale_radar_s : default_duration_s(kind);
    if (start_s + duration_s > run_s) break;
    faults.push_back(Fault{kind, start_s, duration_s});
  }
  return faults;
}

std::vector<Fault> checked_schedule(std::vector<Fault> faults, double run_s) {
  SAS_THROW_UNLESS(std::isfinite(run_s) && run_s > 0.0,
                   "fault schedule: run time must be > 0 s, got ", run_s);
  std::stable_sort(faults.begin(), faults.end(),
                   [](const Fault& a, const Fault& b) { return a.start_s < b.start_s; });
  for (std::size_t i = 0; i < faults.size(); ++i) {
    SAS_THROW_UNLESS(faults[i].end_s() <= run_s, "fault schedule: ", fault_name(faults[i].kind),
                     " at ", faults[i].start_s, " s ends at ", faults[i].end_s(),
                     " s, after the run's ", run_s, " s");
    if (i > 0) {
      SAS_THROW_UNLESS(faults[i].start_s >= faults[i - 1].end_s(),
                       "fault schedule: ", fault_name(faults[i].kind), " at ", faults[i].start_s,
                       " s overlaps ", fault_name(faults[i - 1].kind), " at ",
                       faults[i - 1].start_s, " s (until ", faults[i - 1].end_s(),
                       " s): each fault is judged in its own window");
    }
  }
  return faults;
}

ActiveFaults active_faults(const std::vector<Fault>& faults, double t_s) {
  ActiveFaults active;
  for (const Fault& fault : faults) {
    if (t_s < fault.start_s || t_s >= fault.end_s()) continue;
    switch (fault.kind) {
      case FaultKind::kStaleRadar:
        active.spectra_stopped = true;
        break;
      case FaultKind::kInvalidHeading:
        active.invalid_heading = true;
        break;
      case FaultKind::kDuplicateMessages:
        active.duplicate = true;
        break;
      case FaultKind::kOutOfOrderMessages:
        active.out_of_order = true;
        break;
      case FaultKind::kPublisherRestart:
        active.publisher_down = true;
        break;
      case FaultKind::kFrozenAttitude:
        active.frozen_attitude = true;
        break;
      case FaultKind::kAttitudeSpike:
        active.attitude_spike = true;
        break;
      case FaultKind::kRollDrift:
        active.roll_drift = true;
        active.roll_drift_since_s = fault.start_s;
        break;
    }
  }
  return active;
}

}  // namespace sas::hil_rig
