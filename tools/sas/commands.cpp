#include "commands.h"

namespace sas::cli {

void register_hydrostatics(CLI::App& app);
void register_gz(CLI::App& app);
void register_gz_wave(CLI::App& app);
void register_hull_show(CLI::App& app);
void register_waves(CLI::App& app);
void register_section_coeffs(CLI::App& app);
void register_roll_period(CLI::App& app);
void register_hydro(CLI::App& app);
void register_rao(CLI::App& app);
void register_mathieu(CLI::App& app);
void register_simulate(CLI::App& app);
void register_survey(CLI::App& app);
void register_campaign(CLI::App& app);
void register_sgisc(CLI::App& app);
void register_circ1228(CLI::App& app);
void register_decay(CLI::App& app);
void register_detect(CLI::App& app);
void register_forced_oscillation(CLI::App& app);
void register_validate(CLI::App& app);
void register_polar(CLI::App& app);
void register_record(CLI::App& app);
void register_replay(CLI::App& app);
void register_voyage(CLI::App& app);
void register_nmea_gateway(CLI::App& app);
void register_bridge(CLI::App& app);
#ifdef SAS_HAVE_HIL_RIG
void register_hil(CLI::App& app);
void register_soak(CLI::App& app);
#endif

void register_commands(CLI::App& app) {
  register_hydrostatics(app);
  register_gz(app);
  register_gz_wave(app);
  register_hull_show(app);
  register_waves(app);
  register_section_coeffs(app);
  register_roll_period(app);
  register_hydro(app);
  register_rao(app);
  register_mathieu(app);
  register_simulate(app);
  register_survey(app);
  register_campaign(app);
  register_sgisc(app);
  register_circ1228(app);
  register_decay(app);
  register_detect(app);
  register_forced_oscillation(app);
  register_validate(app);
  register_polar(app);
  register_record(app);
  register_replay(app);
  register_voyage(app);
  register_nmea_gateway(app);
  register_bridge(app);
#ifdef SAS_HAVE_HIL_RIG
  register_hil(app);
  register_soak(app);
#endif
}

}  // namespace sas::cli
