#include "sas/bridge_display/polar_terminal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sas/core/units.h"

namespace sas::bridge_display {

namespace {

// Worse cells rank higher, so a binned column shows the worst of its headings.
int severity(char cell) {
  switch (cell) {
    case 'X':
      return 4;
    case '#':
      return 3;
    case 'o':
      return 2;
    case '.':
      return 1;
    default:
      return 0;
  }
}

const char* background(char cell) {
  switch (cell) {
    case 'X':
    case '#':
      return "\x1b[41;97m";  // red
    case 'o':
      return "\x1b[43;30m";  // yellow
    case '.':
      return "\x1b[42;30m";  // green
    default:
      return "";
  }
}

// Angular distance on the circle [rad], in [0, pi].
double angle_between(double a, double b) {
  const double difference = std::fabs(sas::wrap_to_two_pi(a) - sas::wrap_to_two_pi(b));
  return std::min(difference, 2.0 * sas::kPi - difference);
}

std::size_t nearest_heading(const std::vector<double>& headings_rad, double heading_rad) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < headings_rad.size(); ++j) {
    if (angle_between(headings_rad[j], heading_rad) <
        angle_between(headings_rad[best], heading_rad))
      best = j;
  }
  return best;
}

std::size_t nearest_speed(const std::vector<double>& speeds_m_s, double speed_m_s) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < speeds_m_s.size(); ++i) {
    if (std::fabs(speeds_m_s[i] - speed_m_s) < std::fabs(speeds_m_s[best] - speed_m_s)) best = i;
  }
  return best;
}

}  // namespace

char polar_cell_char(const roll_advisor::PolarCell& cell, double roll_threshold_rad) {
  if (cell.not_recommended) return 'X';
  if (!std::isfinite(cell.max_roll_rad)) return ' ';
  if (cell.max_roll_rad >= roll_threshold_rad) return '#';
  if (cell.max_roll_rad >= 0.5 * roll_threshold_rad) return 'o';
  return '.';
}

std::vector<std::string> polar_terminal_lines(const roll_advisor::PolarLookup& polar,
                                              const PolarTerminalOptions& options) {
  const std::size_t headings = polar.headings_rad.size();
  const std::size_t speeds = polar.speeds_m_s.size();
  if (headings == 0 || speeds == 0 || polar.cells.size() != headings * speeds) {
    return {"polar: no grid in the lookup"};
  }
  const std::size_t columns =
      std::min(headings, static_cast<std::size_t>(std::max(1, options.max_columns)));
  // Column c shows headings [first(c), first(c + 1)).
  const auto first = [&](std::size_t c) { return c * headings / columns; };
  std::optional<std::size_t> ship_column, ship_row;
  if (options.ship_heading_rad && options.ship_speed_m_s &&
      std::isfinite(*options.ship_heading_rad) && std::isfinite(*options.ship_speed_m_s)) {
    const std::size_t j = nearest_heading(polar.headings_rad, *options.ship_heading_rad);
    for (std::size_t c = 0; c < columns; ++c) {
      if (j >= first(c) && j < first(c + 1)) ship_column = c;
    }
    ship_row = nearest_speed(polar.speeds_m_s, *options.ship_speed_m_s);
  }

  std::vector<std::string> lines;
  char text[160];
  std::snprintf(text, sizeof text,
                "Polar (true heading x speed through water), threshold %.0f deg, Hs %.1f m, Tp "
                "%.1f s, waves from %03.0f deg",
                sas::rad_to_deg(polar.roll_threshold_rad), polar.hs_m, polar.tp_s,
                sas::rad_to_deg(sas::wrap_to_two_pi(polar.wave_direction_from_rad)));
  lines.emplace_back(text);
  for (std::size_t row = speeds; row-- > 0;) {
    std::snprintf(text, sizeof text, "%5.1f kn ", sas::m_s_to_kn(polar.speeds_m_s[row]));
    std::string line = text;
    for (std::size_t c = 0; c < columns; ++c) {
      char worst = ' ';
      for (std::size_t j = first(c); j < first(c + 1); ++j) {
        const char cell =
            polar_cell_char(polar.cells[row * headings + j], polar.roll_threshold_rad);
        if (severity(cell) > severity(worst)) worst = cell;
      }
      const bool ship = ship_row == row && ship_column == c;
      const char shown = ship ? '@' : worst;
      if (options.colour) {
        line += ship ? std::string("\x1b[7;1m") : std::string(background(worst));
        line += shown;
        line += "\x1b[0m";
      } else {
        line += shown;
      }
    }
    lines.push_back(line);
  }
  // Heading axis: a label every 10 columns, at the column's first heading.
  std::string axis(9 + columns + 4, ' ');
  axis.replace(0, 8, "hdg deg ");
  for (std::size_t c = 0; c < columns; c += 10) {
    std::snprintf(text, sizeof text, "%03.0f",
                  sas::rad_to_deg(sas::wrap_to_two_pi(polar.headings_rad[first(c)])));
    axis.replace(9 + c, 3, text);
  }
  while (!axis.empty() && axis.back() == ' ') axis.pop_back();
  lines.push_back(axis);
  lines.emplace_back(
      "  '.' below half threshold  'o' below threshold  '#' above  'X' not recommended  "
      "'@' ship");
  return lines;
}

}  // namespace sas::bridge_display
