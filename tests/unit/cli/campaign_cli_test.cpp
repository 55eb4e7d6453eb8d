// sas campaign end to end (issue 22) on the two-loading barge of campaign_fixture.h: plan, one
// chunk, a merge refused while chunks are missing, the rest resumed, the merge into one campaign
// database whose polars equal the plain survey's and whose statistics are the report's rows
// counted again; the cost estimate's arithmetic; bad campaigns refused naming the field; an
// edited campaign refused at run; `sas polar --hs --tp --loading --json` on and off the grid.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "campaign_fixture.h"
#include "sas/io/polar_database_file.h"
#include "sas_cli_runner.h"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;
using sas::test::CampaignFolder;
using sas::test::CliResult;
using sas::test::parse_one_object;
using sas::test::run_sas;

double number(const google::protobuf::Struct& json, const char* key) {
  const auto it = json.fields().find(key);
  EXPECT_NE(it, json.fields().end()) << key;
  return it == json.fields().end() ? std::nan("") : it->second.number_value();
}

// Each row's (max roll, first exceedance) by run identifier.
std::map<std::size_t, std::pair<double, double>> report_rows(const fs::path& report) {
  std::ifstream in(report);
  std::string line;
  std::getline(in, line);
  std::map<std::size_t, std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    if (line.back() == ',') f.emplace_back();
    rows[std::stoul(f[0].substr(4))] = {std::stod(f[1]), f[14].empty() ? NAN : std::stod(f[14])};
  }
  return rows;
}

TEST(CampaignCli, PlanRunResumeAndMergeGiveTheSurveysPolarsAndTheirStatistics) {
  const CampaignFolder folder("run");
  const std::string env = folder.environment();
  const fs::path campaign = folder.write_campaign("c.pbtxt");
  const fs::path out = folder.dir() / "out", manifest = out / "campaign.json";
  CliResult r = run_sas(
      "campaign plan --campaign " + campaign.string() + " --out " + out.string() + " --json", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  google::protobuf::Struct plan = parse_one_object(r.out);
  EXPECT_EQ(number(plan, "runs"), 2 * 4 * 3 * 2 * 2);
  EXPECT_EQ(number(plan, "chunks"), 4);

  r = run_sas("campaign run --manifest " + manifest.string() + " --index 2", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_sas("campaign merge --manifest " + manifest.string() + " --out x.pb", env);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("chunks not finished: 0, 1"));
  // Every chunk here: the one done is kept, the others run.
  r = run_sas("campaign run --manifest " + manifest.string() + " --json", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("4 of 4 chunks done"));
  const google::protobuf::Struct ran = parse_one_object(r.out);
  EXPECT_EQ(number(ran, "chunks_resumed"), 1);
  EXPECT_EQ(number(ran, "chunks_this_session"), 3);
  const fs::path db_path = folder.dir() / "campaign.pb";
  r = run_sas(
      "campaign merge --manifest " + manifest.string() + " --out " + db_path.string() + " --json",
      env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(number(parse_one_object(r.out), "polars"), 8);

  // The plain survey of LC1 with the campaign's flags.
  const fs::path survey = folder.dir() / "survey";
  r = run_sas("survey --vessel " + (folder.dir() / "vessel").string() +
                  " --loading LC1 --spectrum jonswap --hs 1:2:1 --tp 6,8 --components 11 "
                  "--realisations 2 --heading 0:180:90 --speed-kn 0,5 --duration 60 --dt 0.5 "
                  "--threshold 2 --out " +
                  survey.string(),
              env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<sas::io::PolarDatabase> all = sas::io::read_polar_databases(db_path.string());
  ASSERT_EQ(all.size(), 2U);
  const sas::io::PolarDatabase& lc1 = all[0];
  EXPECT_EQ(lc1.loading, "LC1");
  EXPECT_EQ(all[1].loading, "LC2");
  EXPECT_LT(all[1].gm_m, lc1.gm_m);
  EXPECT_EQ(lc1.fingerprint.model_version, sas::io::kPolarModelVersion);
  EXPECT_EQ(lc1.fingerprint.digest, sas::io::polar_fingerprint_digest(lc1.fingerprint));
  EXPECT_TRUE(lc1.campaign.headings_mirrored);
  EXPECT_EQ(sas::io::polar_database_refusal(lc1, "barge"), "");
  const sas::io::PolarDatabase plain = sas::io::read_polar_database((survey / "polar.pb").string());
  ASSERT_EQ(plain.polars.size(), lc1.polars.size());
  const auto rows = report_rows(survey / "report.csv");
  for (std::size_t s = 0; s < plain.polars.size(); ++s) {
    const sas::io::Polar& p = lc1.polars[s];
    EXPECT_EQ(p.max_roll_deg, plain.polars[s].max_roll_deg) << "sea state " << s;
    EXPECT_EQ(p.mean_max_roll_deg, plain.polars[s].mean_max_roll_deg) << "sea state " << s;
    const std::size_t cells = p.max_roll_deg.size();
    ASSERT_EQ(p.exceedance_threshold_deg, (std::vector<double>{2.0, 5.0}));
    for (std::size_t c = 0; c < cells; ++c) {
      // The cell's two realisations from the report (index = (s * cells + c) * 2 + r).
      const auto [a, ta] = rows.at((s * cells + c) * 2);
      const auto [b, tb] = rows.at((s * cells + c) * 2 + 1);
      EXPECT_DOUBLE_EQ(p.exceedance_probability[c], ((a > 2.0) + (b > 2.0)) / 2.0);
      EXPECT_DOUBLE_EQ(p.exceedance_probability[cells + c], ((a > 5.0) + (b > 5.0)) / 2.0);
      EXPECT_NEAR(p.p95_max_roll_deg[c], std::min(a, b) + 0.95 * std::abs(a - b), 1e-9);
      const double earliest = std::isnan(ta) ? tb : std::isnan(tb) ? ta : std::min(ta, tb);
      if (std::isnan(earliest))
        EXPECT_TRUE(std::isnan(p.first_exceedance_s[c]));
      else
        EXPECT_DOUBLE_EQ(p.first_exceedance_s[c], earliest);
    }
  }

  // The lookup of an on-grid sea state is that polar; outside the grid it is refused by name.
  r = run_sas("polar --db " + db_path.string() + " --loading LC1 --hs 2 --tp 8 --json", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const google::protobuf::Struct on_grid = parse_one_object(r.out);
  EXPECT_EQ(number(on_grid, "cells"), 6);
  EXPECT_EQ(number(on_grid, "cells_without_result"), 0);
  double largest = 0.0;
  for (const sas::io::Polar& p : lc1.polars)
    if (p.sea_state.hs_m == 2.0 && p.sea_state.tp_s == 8.0)
      for (double v : p.max_roll_deg) largest = std::max(largest, v);
  EXPECT_DOUBLE_EQ(number(on_grid, "max_roll_deg"), largest);
  EXPECT_TRUE(on_grid.fields().contains("max_p_exceed_25_deg"));
  // The ship and the advised heading marked on the drawing (a diamond each; one when they are
  // the same, labelled "ship (advised)").
  const fs::path svg = folder.dir() / "storm.svg";
  r = run_sas("polar --db " + db_path.string() + " --loading LC2 --hs 1.5 --tp 7 --svg " +
                  svg.string() +
                  " --ship-heading-deg 80 --ship-speed-kn 5 --threshold-deg 50 "
                  "--json",
              env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const google::protobuf::Struct marked = parse_one_object(r.out);
  // Below 50 deg everywhere: the grid heading nearest the ship's 80 deg.
  // Below 50 deg everywhere: the grid heading nearest the ship's 80 deg.
  EXPECT_EQ(number(marked, "advised_heading_deg"), 90.0);
  std::ifstream drawn(svg);
  const std::string text{std::istreambuf_iterator<char>(drawn), std::istreambuf_iterator<char>()};
  std::size_t markers = 0;
  for (std::size_t at = text.find("class=\"marker\""); at != std::string::npos;
       at = text.find("class=\"marker\"", at + 1))
    ++markers;
  EXPECT_EQ(markers, 2U);
  EXPECT_THAT(text, HasSubstr(">advised<"));
  r = run_sas("polar --db " + db_path.string() + " --loading LC1 --hs 3 --tp 8 --json", env);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, AllOf(HasSubstr("--hs 3"), HasSubstr("outside the database")));
  r = run_sas("polar --db " + db_path.string() + " --hs 1.5 --tp 7 --json", env);
  EXPECT_THAT(r.err, HasSubstr("give --loading"));
}

TEST(CampaignCli, CostEstimateIsRunsOverTheMeasuredRate) {
  const CampaignFolder folder("cost");
  const fs::path campaign = folder.write_campaign("c.pbtxt");
  const CliResult r = run_sas("campaign plan --campaign " + campaign.string() +
                                  " --runs-per-core-second 0.5 --cores-per-node 4 --json",
                              folder.environment());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const google::protobuf::Struct json = parse_one_object(r.out);
  // 96 runs at 0.5 runs per core-second: 192 core-seconds.
  EXPECT_NEAR(number(json, "core_hours"), 192.0 / 3600.0, 1e-12);
  EXPECT_NEAR(number(json, "hours_on_10_nodes"), 192.0 / 3600.0 / 40.0, 1e-12);
  EXPECT_NEAR(number(json, "hours_on_100_nodes"), 192.0 / 3600.0 / 400.0, 1e-12);
  EXPECT_FALSE(fs::exists(folder.dir() / "campaign.json"));  // estimated, not planned
}

TEST(CampaignCli, BadCampaignsAreRefusedNamingTheFieldAndTheFile) {
  const CampaignFolder folder("bad");
  const auto error_of = [&](const std::string& from, const std::string& to) {
    const fs::path campaign = folder.write_campaign("bad.pbtxt", from, to);
    const CliResult r = run_sas("campaign plan --campaign " + campaign.string() + " --out " +
                                    (folder.dir() / "out").string(),
                                folder.environment());
    EXPECT_NE(r.exit_code, 0) << from << " -> " << to;
    EXPECT_THAT(r.err, HasSubstr("bad.pbtxt")) << r.err;
    return r.err;
  };
  EXPECT_THAT(error_of("hs_m { start: 1 end: 2 step: 1 }", "hs_m { }"),
              HasSubstr("sea_states.hs_m is empty"));
  EXPECT_THAT(error_of("hs_m { start: 1 end: 2 step: 1 }", "hs_m { start: 2 end: 1 step: 1 }"),
              HasSubstr("sea_states.hs_m is empty: end 1 is below start 2"));
  EXPECT_THAT(error_of("speed_kn { values: [0, 5] }", "speed_kn { start: 0 end: 5 step: 0 }"),
              HasSubstr("speed_kn.step must be > 0"));
  EXPECT_THAT(error_of("spreading: \"long-crested\"", "spreading: \"cos-2s\""),
              HasSubstr("sea_states.spreading 'cos-2s' is not supported"));
  EXPECT_THAT(error_of("start: 0 end: 180 step: 90", "start: 0 end: 270 step: 90"),
              HasSubstr("relative_heading_deg value 270 is outside 0..180"));
  EXPECT_THAT(error_of("names: [\"LC1\", \"LC2\"]", "names: [\"LC9\"]"),
              AllOf(HasSubstr("loadings.names"), HasSubstr("LC9")));
  EXPECT_THAT(error_of("names: [\"LC1\", \"LC2\"]", "gm_min_m: 5 gm_max_m: 6"),
              AllOf(HasSubstr("no loading of vessel 'barge' has GM in 5..6 m"), HasSubstr("LC1 ")));
  EXPECT_THAT(error_of("realisations: 2", "realisations: 0"),
              HasSubstr("realisations must be >= 1, got 0"));
  EXPECT_THAT(
      error_of("duration_s: 60", "durations: 60"),
      HasSubstr("line 10, column 10: Message type \"sas.campaign.v1.Campaign\" has no field "
                "named \"durations\""));
}

TEST(CampaignCli, ACampaignEditedAfterItsPlanIsRefused) {
  const CampaignFolder folder("edited");
  const fs::path campaign = folder.write_campaign("c.pbtxt");
  const fs::path out = folder.dir() / "out";
  ASSERT_EQ(run_sas("campaign plan --campaign " + campaign.string() + " --out " + out.string(),
                    folder.environment())
                .exit_code,
            0);
  folder.write_campaign("c.pbtxt", "duration_s: 60", "duration_s: 50");
  const CliResult r =
      run_sas("campaign run --manifest " + (out / "campaign.json").string() + " --index 0",
              folder.environment());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err,
              AllOf(HasSubstr("c.pbtxt changed since it was planned"), HasSubstr("plan it again")));
  // Planning the edited campaign into the same folder is refused too.
  const CliResult again =
      run_sas("campaign plan --campaign " + campaign.string() + " --out " + out.string(),
              folder.environment());
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.err, HasSubstr("holds another campaign's plan"));
}

// Interpolation against a direct survey at an off-grid sea state (Hs 1.5 m, Tp 7 s, the centre
// of the campaign's Hs {1, 2} x Tp {6, 8} cell): the lookup of `sas polar --hs --tp` (the
// service's interpolation) against `sas survey` at that sea state, over the 6 cells of LC1.
// Bound: RMS difference of the worst maximum roll within 10 % of the direct survey's RMS roll
// (measured 2026-12-24: RMS 0.040 deg, max 0.098 deg against an RMS roll of 2.11 deg, 1.9 %; the
// bound leaves five times that); the direct survey draws other waves (its seeds derive from its
// own sea state), so the bound holds the interpolation error and the realisations' scatter.
TEST(CampaignCli, InterpolatedPolarIsCloseToADirectSurveyOffTheGrid) {
  const CampaignFolder folder("interp");
  const std::string env = folder.environment();
  const fs::path out = folder.dir() / "out", db = folder.dir() / "db.pb";
  ASSERT_EQ(run_sas("campaign plan --campaign " + folder.write_campaign("c.pbtxt").string() +
                        " --out " + out.string(),
                    env)
                .exit_code,
            0);
  ASSERT_EQ(run_sas("campaign run --manifest " + (out / "campaign.json").string(), env).exit_code,
            0);
  ASSERT_EQ(run_sas("campaign merge --manifest " + (out / "campaign.json").string() + " --out " +
                        db.string(),
                    env)
                .exit_code,
            0);
  CliResult r = run_sas("polar --db " + db.string() + " --loading LC1 --hs 1.5 --tp 7 --json", env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const google::protobuf::Struct json = parse_one_object(r.out);
  const auto& cells = json.fields().at("max_roll_deg_by_cell").list_value().values();
  const fs::path direct = folder.dir() / "direct";
  r = run_sas("survey --vessel " + (folder.dir() / "vessel").string() +
                  " --loading LC1 --spectrum jonswap --hs 1.5 --tp 7 --components 11 "
                  "--realisations 2 --heading 0:180:90 --speed-kn 0,5 --duration 60 --dt 0.5 "
                  "--threshold 2 --out " +
                  direct.string(),
              env);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const sas::io::Polar survey =
      sas::io::read_polar_database((direct / "polar.pb").string()).polars.front();
  ASSERT_EQ(static_cast<std::size_t>(cells.size()), survey.max_roll_deg.size());
  double sum_sq = 0.0, sum_sq_direct = 0.0, largest = 0.0;
  for (int c = 0; c < cells.size(); ++c) {
    const double d = cells[c].number_value() - survey.max_roll_deg[static_cast<std::size_t>(c)];
    sum_sq += d * d;
    sum_sq_direct += survey.max_roll_deg[static_cast<std::size_t>(c)] *
                     survey.max_roll_deg[static_cast<std::size_t>(c)];
    largest = std::max(largest, std::abs(d));
  }
  const double rms = std::sqrt(sum_sq / cells.size());
  const double rms_direct = std::sqrt(sum_sq_direct / cells.size());
  std::printf(
      "interpolated vs direct at Hs 1.5 m Tp 7 s: RMS %.3f deg, max %.3f deg (direct RMS "
      "roll %.3f deg)\n",
      rms, largest, rms_direct);
  EXPECT_LT(rms, 0.10 * rms_direct);
}

}  // namespace
