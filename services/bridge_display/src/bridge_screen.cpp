#include "sas/bridge_display/bridge_screen.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sas/bridge_display/bridge_lines.h"
#include "sas/bridge_display/polar_terminal.h"
#include "sas/core/units.h"

namespace sas::bridge_display {

using roll_advisor::AlertPriority;
using roll_advisor::AlertState;

namespace {

std::string fit(const std::string& text, int width) {
  return text.size() > static_cast<std::size_t>(width) ? text.substr(0, width) : text;
}

// Priority colours of IEC 62923 displays: alarms red, warnings yellow, cautions plain.
const char* priority_colour(AlertPriority priority) {
  switch (priority) {
    case AlertPriority::kEmergencyAlarm:
    case AlertPriority::kAlarm:
      return "\x1b[1;31m";
    case AlertPriority::kWarning:
      return "\x1b[33m";
    case AlertPriority::kCaution:
      return "";
  }
  return "";
}

std::string number(const char* format, double value) {
  if (!std::isfinite(value)) return "n/a";
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

double wrapped_deg(double angle_rad) { return sas::rad_to_deg(sas::wrap_to_two_pi(angle_rad)); }

void add_risk(const RollRisk& risk, int width, std::vector<std::string>& lines) {
  const auto& c = risk.condition;
  lines.push_back(fit("RISK at " + utc_time_text(risk.stamp_ns) + " (evaluation " +
                          std::to_string(risk.evaluation_id) + ", " +
                          std::to_string(risk.ensemble_size) + " realisations, horizon " +
                          number("%.0f s", risk.horizon_s) + ")",
                      width));
  lines.push_back(
      fit("  Heading " + number("%03.0f deg", wrapped_deg(c.heading_rad)) + "  STW " +
              number("%.1f kn", sas::m_s_to_kn(c.speed_m_s)) + "  Hs " + number("%.1f m", c.hs_m) +
              "  Tp " + number("%.1f s", c.tp_s) + "  waves from " +
              number("%03.0f deg", wrapped_deg(c.wave_direction_from_rad)) + "  rel. heading " +
              number("%.0f deg", wrapped_deg(c.relative_wave_heading_rad)) + "  loading " +
              c.loading_name,
          width));
  std::string roll = "  Max roll: expected " +
                     number("%.1f deg", sas::rad_to_deg(risk.expected_max_roll_rad)) + "  p95 " +
                     number("%.1f deg", sas::rad_to_deg(risk.p95_max_roll_rad));
  for (const auto& exceedance : risk.exceedance) {
    roll += "  P(>" + number("%.0f", sas::rad_to_deg(exceedance.threshold_rad)) + " deg) " +
            number("%.2f", exceedance.probability);
  }
  lines.push_back(fit(roll, width));
  lines.push_back(
      fit("  Time to onset " +
              (std::isfinite(risk.time_to_onset_s) ? number("%.0f s", risk.time_to_onset_s)
                                                   : std::string("none within the horizon")) +
              "  Screening " + screening_text(risk.screening),
          width));
  if (risk.recommendation) {
    lines.push_back(fit(
        "  ADVICE: heading " + number("%03.0f deg", wrapped_deg(risk.recommendation->heading_rad)) +
            " at " + number("%.1f kn", sas::m_s_to_kn(risk.recommendation->speed_m_s)) + " (p95 " +
            number("%.1f deg", sas::rad_to_deg(risk.recommendation->p95_max_roll_rad)) +
            ")  - advisory, the officer decides",
        width));
  } else {
    lines.push_back(fit("  ADVICE: no change recommended", width));
  }
}

}  // namespace

std::vector<std::string> screen_lines(const BridgeState& state, const ScreenOptions& options) {
  const int width = std::max(40, options.width);
  std::vector<std::string> lines;
  std::string header = "SHIPATSEA PARAMETRIC ROLL - BRIDGE  " + utc_time_text(options.now_ns);
  for (const auto& [service, health] : state.health()) {
    std::string text = health_line(health);
    header += "  |" + text.substr(text.find(" HEALTH ") + 7);
  }
  lines.push_back(fit(header, width));

  // Alerts, most urgent first.
  const std::vector<Alert> active = state.active_alerts();
  const std::optional<AlertKey> selected = state.selected();
  lines.push_back("ALERTS: " + std::to_string(active.size()) + " active");
  if (active.empty()) lines.emplace_back("  (none)");
  for (const Alert& alert : active) {
    const bool is_selected = selected && *selected == AlertKey{alert.id, alert.instance};
    char head[96];
    std::snprintf(head, sizeof head, "%c %-15s %-24s %s  %s  ", is_selected ? '>' : ' ',
                  priority_text(alert.priority), state_text(alert.state),
                  utc_time_text(alert.last_change_ns).c_str(),
                  alert.category == roll_advisor::AlertCategory::kA   ? "A"
                  : alert.category == roll_advisor::AlertCategory::kB ? "B"
                                                                      : "C");
    const std::string text = fit(head + alert.text, width);
    const char* colour = options.colour ? priority_colour(alert.priority) : "";
    lines.push_back(*colour != '\0' ? std::string(colour) + text + "\x1b[0m" : text);
  }
  lines.emplace_back("");

  if (state.risk()) {
    add_risk(*state.risk(), width, lines);
  } else {
    lines.emplace_back("RISK: no evaluation received yet");
  }
  lines.emplace_back("");

  if (state.polar()) {
    PolarTerminalOptions polar_options;
    polar_options.max_columns = width - 10;
    polar_options.colour = options.colour;
    if (state.risk()) {
      polar_options.ship_heading_rad = state.risk()->condition.heading_rad;
      polar_options.ship_speed_m_s = state.risk()->condition.speed_m_s;
    }
    for (std::string& line : polar_terminal_lines(*state.polar(), polar_options)) {
      lines.push_back(options.colour ? line : fit(line, width));
    }
  } else {
    lines.emplace_back("POLAR: no lookup received yet");
  }
  lines.emplace_back("");
  lines.push_back(
      fit("keys: up/down select  a acknowledge  s silence (30 s)  e export polar  q quit" +
              (options.status.empty() ? std::string() : "   | " + options.status),
          width));
  const auto height = static_cast<std::size_t>(std::max(5, options.height));
  if (lines.size() > height) lines.erase(lines.begin() + (height - 1), lines.end() - 1);
  return lines;
}

}  // namespace sas::bridge_display
