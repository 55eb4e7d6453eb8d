// The demo's polar lookup for its storm (issue 22): config/service/demo.pbtxt's databases, the
// voyage's storm (JONSWAP Hs 7 m, Tp 13 s, gamma 3.3, waves from the north), each of the C11's
// loadings: the bundled campaign database serves it and no cell is without a result inside its
// range (every true heading x speed 0-20 kn), with P(exceed 25 deg) in every cell. Outside the
// range (Hs 11 m) every cell says no result and the reason names the range.
#ifdef SAS_HAVE_RISK
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sas/core/units.h"
#include "sas/roll_advisor/polar_guidance.h"
#include "sas/roll_advisor/service_config.h"

namespace {

using namespace sas::roll_advisor;
using ::testing::HasSubstr;

TEST(DemoStormPolar, TheStormLookupHasAResultInEveryCellForEachLoading) {
  const ServiceConfig config = load_service_config(std::filesystem::path(SAS_SOURCE_DIR) /
                                                   "config" / "service" / "demo.pbtxt");
  ASSERT_TRUE(config.polar.has_value());
  PolarCatalogue catalogue;
  for (const std::filesystem::path& path : config.polar_database_paths)
    ASSERT_EQ(catalogue.load(path, "c11"), "") << path;
  PolarSeaQuery storm;
  storm.spectrum_type = SpectrumType::kJonswap;
  storm.hs_m = 7.0;
  storm.tp_s = 13.0;
  storm.tz_s = 10.1;  // not a key of the campaign's (Tp) polars
  storm.wave_direction_from_rad = 0.0;
  for (const char* loading : {"LC1", "LC2"}) {
    const PolarCatalogue::LoadingBlend blend = catalogue.blend_loading(loading, std::nan(""));
    ASSERT_EQ(blend.entries.size(), 1U) << loading;
    EXPECT_EQ(blend.entries.front()->name, std::string("c11_sea_states.pb (") + loading + ")");
    std::string reason = "unset";
    const PolarLookup lookup =
        make_polar_lookup(blend, loading, std::nan(""), storm, {}, *config.polar, &reason);
    EXPECT_EQ(reason, "") << loading;
    EXPECT_EQ(
        lookup.headings_rad.size(),
        static_cast<std::size_t>(std::lround(2.0 * sas::kPi / config.polar->heading_step_rad)));
    EXPECT_EQ(lookup.speeds_m_s.size(), 11U);  // 0-20 kn every 2 kn
    std::size_t without = 0;
    for (const PolarCell& cell : lookup.cells) {
      if (cell.provenance != PolarProvenance::kDatabase || std::isnan(cell.max_roll_rad) ||
          std::isnan(cell.exceedance_probability))
        ++without;
    }
    EXPECT_EQ(without, 0U) << loading << ": of " << lookup.cells.size() << " cells";

    PolarSeaQuery outside = storm;
    outside.hs_m = 11.0;
    const PolarLookup beyond =
        make_polar_lookup(blend, loading, std::nan(""), outside, {}, *config.polar, &reason);
    EXPECT_THAT(reason, HasSubstr("sea state outside the database"));
    EXPECT_THAT(reason, HasSubstr("2..10 m"));
    for (const PolarCell& cell : beyond.cells) EXPECT_EQ(cell.provenance, PolarProvenance::kNone);
  }
}

}  // namespace
#endif  // SAS_HAVE_RISK
