// The bundled voyage config/voyages/c11_head_sea_parametric: the committed recording is the
// rendering of its script, small enough to ship, and the C11 proxy (LC1, natural roll period
// 22.78 s from config/vessels/c11) meets the MSC.1/Circ.1228 parametric-roll conditions in the
// storm's head seas and no longer after the course and speed change. Reference: Circ.1228's
// deep-water encounter period (libs/parametric, itself tested against the circular's formulas),
// checked here once by hand: T_E = 2 pi / (omega + omega^2 U / g) in head seas.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sas/core/units.h"
#include "sas/parametric/circ1228.h"
#include "sas/voyage_tools/cdr_codec.h"
#include "sas/voyage_tools/cdr_recording.h"
#include "sas/voyage_tools/voyage_generator.h"

namespace {

namespace vt = sas::voyage_tools;

const std::string kDir = std::string(SAS_SOURCE_DIR) + "/config/voyages/";
constexpr double kLpp = 262.0;          // config/vessels/c11/vessel.pbtxt
constexpr double kRollPeriodS = 22.78;  // LC1 natural_roll_period_s

TEST(BundledVoyage, RecordingIsTheRenderingOfItsScript) {
  const vt::VoyageScript script = vt::load_voyage_script(kDir + "c11_head_sea_parametric.pbtxt");
  const std::string recording = kDir + "c11_head_sea_parametric.mcap";
  EXPECT_EQ(vt::read_cdr_recording(recording), vt::render_voyage(script))
      << "regenerate it: sas voyage generate --script config/voyages/"
         "c11_head_sea_parametric.pbtxt --out config/voyages/c11_head_sea_parametric.mcap";
  EXPECT_LT(std::filesystem::file_size(recording), 2U * 1024U * 1024U);
  EXPECT_GE(script.duration_s(), 2.0 * 3600.0);
  EXPECT_LE(script.duration_s(), 3.0 * 3600.0);
  EXPECT_DOUBLE_EQ(script.gm_m, 1.973);  // LC1 of config/vessels/c11
  EXPECT_EQ(script.loading_name, "LC1");
  EXPECT_DOUBLE_EQ(script.measured_roll_period_s, kRollPeriodS);
}

TEST(BundledVoyage, MeetsParametricRollConditionsInHeadSeasThenClears) {
  const vt::VoyageScript script = vt::load_voyage_script(kDir + "c11_head_sea_parametric.pbtxt");
  int susceptible_before_turn = 0, susceptible_after_turn = 0, high_seas_after_turn = 0;
  double peak_hs = 0.0;
  for (double t = 0.0; t <= script.duration_s(); t += script.spectrum_period_s) {
    const vt::SeaState sea = vt::sea_at(script, t);
    const vt::NavPoint nav = vt::nav_at(script, t);
    peak_hs = std::max(peak_hs, sea.hs_m);
    // Relative wave heading: 180 deg = head seas (waves from dead ahead).
    const double relative_deg =
        std::fmod(180.0 - (nav.heading_deg - sea.direction_from_deg) + 720.0, 360.0);
    sas::parametric::Circ1228Input input;
    input.ship_length = kLpp;
    input.natural_roll_period = kRollPeriodS;
    input.heading = sas::deg_to_rad(relative_deg);
    input.speed = sas::kn_to_m_s(nav.speed_kn);
    input.wave_period = sea.tp_s;
    const auto result = sas::parametric::check_circ1228(input);
    const bool dangerous = result.parametric_roll_conditions && sea.hs_m >= 5.0;
    if (t < 6000.0) susceptible_before_turn += dangerous ? 1 : 0;
    if (t >= 6300.0) {  // after the 5-minute turn
      susceptible_after_turn += result.parametric_roll_conditions ? 1 : 0;
      high_seas_after_turn += sea.hs_m >= 5.0 ? 1 : 0;
    }
  }
  EXPECT_GE(peak_hs, 6.0);
  EXPECT_LE(peak_hs, 8.0);
  // 50 min of peak before the turn (3000..6000 s) = 16 spectra, plus the late build.
  EXPECT_GE(susceptible_before_turn, 16);
  EXPECT_EQ(susceptible_after_turn, 0);
  EXPECT_GE(high_seas_after_turn, 3);  // cleared by the course change, not by the calm

  // By hand at the peak: Tp 13 s, 8 kn in head seas.
  const double omega = 2.0 * sas::kPi / 13.0;
  const double speed = sas::kn_to_m_s(8.0);
  const double encounter_period = 2.0 * sas::kPi / (omega + omega * omega * speed / 9.80665);
  EXPECT_NEAR(encounter_period / (kRollPeriodS / 2.0), 0.949, 0.005);
  const double wave_length = 9.80665 * 13.0 * 13.0 / (2.0 * sas::kPi);
  EXPECT_NEAR(wave_length / kLpp, 1.007, 0.005);
}

}  // namespace
