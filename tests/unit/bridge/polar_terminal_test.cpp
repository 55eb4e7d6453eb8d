// The polar grid in the terminal: cell characters against the threshold, fastest speed on top,
// the ship's heading and speed marked at the nearest cell (the short way round the compass),
// headings binned into the columns available with the worst cell of each bin shown, and the
// screen showing alerts, risk and polar together.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sas/bridge_display/bridge_screen.h"
#include "sas/bridge_display/polar_terminal.h"
#include "sas/core/units.h"

namespace sas::bridge_display {
namespace {

using roll_advisor::PolarCell;

// 3 speeds (0, 5, 10 kn) x 4 headings (0, 90, 180, 270 deg); threshold 20 deg.
PolarLookup small_polar() {
  PolarLookup polar;
  polar.stamp_ns = 1'797'163'200'000'000'000LL;
  polar.roll_threshold_rad = sas::deg_to_rad(20.0);
  polar.speeds_m_s = {0.0, sas::kn_to_m_s(5.0), sas::kn_to_m_s(10.0)};
  for (double h : {0.0, 90.0, 180.0, 270.0}) polar.headings_rad.push_back(sas::deg_to_rad(h));
  polar.cells.assign(12, PolarCell{sas::deg_to_rad(5.0), 0.0, false,
                                   roll_advisor::PolarProvenance::kDatabase, false});
  polar.cells[0 * 4 + 1].max_roll_rad = sas::deg_to_rad(12.0);  // 0 kn, 090: 'o'
  polar.cells[1 * 4 + 2].max_roll_rad = sas::deg_to_rad(25.0);  // 5 kn, 180: '#'
  polar.cells[2 * 4 + 3].not_recommended = true;                // 10 kn, 270: 'X'
  polar.cells[2 * 4 + 0].max_roll_rad = std::numeric_limits<double>::quiet_NaN();  // no data
  return polar;
}

TEST(PolarTerminal, CellCharactersAgainstTheThreshold) {
  const double threshold = sas::deg_to_rad(20.0);
  PolarCell cell{sas::deg_to_rad(9.9), 0.0, false, roll_advisor::PolarProvenance::kDatabase, false};
  EXPECT_EQ(polar_cell_char(cell, threshold), '.');
  cell.max_roll_rad = sas::deg_to_rad(10.0);
  EXPECT_EQ(polar_cell_char(cell, threshold), 'o');
  cell.max_roll_rad = sas::deg_to_rad(20.0);
  EXPECT_EQ(polar_cell_char(cell, threshold), '#');
  cell.max_roll_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(polar_cell_char(cell, threshold), ' ');
  cell.not_recommended = true;
  EXPECT_EQ(polar_cell_char(cell, threshold), 'X');
}

TEST(PolarTerminal, RowsBySpeedFastestOnTopWithTheShipMarked) {
  PolarTerminalOptions options;
  // Heading 350 deg is nearest to 0 deg (10 deg away), not to 270; 5.4 kn nearest to 5 kn.
  options.ship_heading_rad = sas::deg_to_rad(350.0);
  options.ship_speed_m_s = sas::kn_to_m_s(5.4);
  const std::vector<std::string> lines = polar_terminal_lines(small_polar(), options);
  ASSERT_EQ(lines.size(), 6U);  // title, 3 speeds, axis, legend
  EXPECT_EQ(lines[1], " 10.0 kn  ..X");
  EXPECT_EQ(lines[2], "  5.0 kn @.#.");
  EXPECT_EQ(lines[3], "  0.0 kn .o..");
  EXPECT_EQ(lines[4], "hdg deg  000");
  EXPECT_NE(lines[0].find("threshold 20 deg"), std::string::npos);
}

TEST(PolarTerminal, NarrowTerminalShowsTheWorstCellOfEachBin) {
  PolarTerminalOptions options;
  options.max_columns = 2;  // headings {0, 90} and {180, 270}
  const std::vector<std::string> lines = polar_terminal_lines(small_polar(), options);
  EXPECT_EQ(lines[1], " 10.0 kn .X");
  EXPECT_EQ(lines[2], "  5.0 kn .#");
  EXPECT_EQ(lines[3], "  0.0 kn o.");
  // Colour wraps every cell in an ANSI background and resets it.
  options.colour = true;
  const std::vector<std::string> coloured = polar_terminal_lines(small_polar(), options);
  EXPECT_NE(coloured[1].find("\x1b[41;97mX\x1b[0m"), std::string::npos);
  EXPECT_NE(coloured[3].find("\x1b[43;30mo\x1b[0m"), std::string::npos);
}

TEST(PolarTerminal, BadGridSaysSo) {
  PolarLookup polar = small_polar();
  polar.cells.pop_back();
  EXPECT_EQ(polar_terminal_lines(polar, {}),
            std::vector<std::string>{"polar: no grid in the lookup"});
}

TEST(BridgeScreen, ShowsAlertsRiskPolarAndKeysWithinTheWidth) {
  BridgeState state;
  Alert alarm;
  alarm.id = 3001;
  alarm.instance = 1;
  alarm.revision = 1;
  alarm.priority = roll_advisor::AlertPriority::kAlarm;
  alarm.state = roll_advisor::AlertState::kActiveUnacknowledged;
  alarm.text = "Parametric roll p95 31 deg";
  state.apply(alarm);
  RollRisk risk;
  risk.evaluation_id = 1;
  risk.condition.heading_rad = sas::deg_to_rad(180.0);
  risk.condition.speed_m_s = sas::kn_to_m_s(5.0);
  risk.p95_max_roll_rad = sas::deg_to_rad(31.0);
  state.apply(risk);
  state.apply(small_polar());
  ScreenOptions options;
  options.width = 60;
  options.height = 40;
  const std::vector<std::string> lines = screen_lines(state, options);
  bool alert_row = false, polar_row = false;
  for (const std::string& line : lines) {
    EXPECT_LE(line.size(), 60U) << line;
    alert_row = alert_row || line.rfind("> ALARM", 0) == 0;
    polar_row = polar_row || line == "  5.0 kn ..@.";  // the ship at 180 deg, 5 kn
  }
  EXPECT_TRUE(alert_row);
  EXPECT_TRUE(polar_row);
  EXPECT_EQ(lines.back().rfind("keys:", 0), 0U);
  // A short terminal drops lines but keeps the keys.
  options.height = 6;
  const std::vector<std::string> short_lines = screen_lines(state, options);
  EXPECT_EQ(short_lines.size(), 6U);
  EXPECT_EQ(short_lines.back().rfind("keys:", 0), 0U);
}

}  // namespace
}  // namespace sas::bridge_display
