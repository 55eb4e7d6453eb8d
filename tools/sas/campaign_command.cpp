// sas campaign: a polar campaign (idl/polar_campaign.proto) planned into survey chunks, run
// chunk by chunk (one --index, as a Slurm array task or a Kubernetes Indexed Job pod does, or
// every chunk on this machine's cores), resumed where it stopped, and merged into one campaign
// polar database (idl/polar_database.proto schema 2: every loading, the per-cell statistics and
// the fingerprint).
//
//   sas campaign plan --campaign config/campaigns/c11_sea_states.pbtxt --out DIR
//   sas campaign run --manifest DIR/campaign.json [--index I]   (default: every chunk here)
//   sas campaign merge --manifest DIR/campaign.json --out c11_sea_states.pb
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "campaign_definition.h"
#include "campaign_manifest.h"
#include "campaign_merge.h"
#include "sas/core/check.h"
#include "sas/io/json_object.h"
#include "survey_cluster.h"
#include "survey_options.h"

namespace sas::cli {

namespace campaign_command {

namespace fs = std::filesystem;

struct Options {
  std::string campaign;
  std::string out;
  std::string manifest;
  std::optional<long long> index;
  unsigned threads = 0;
  double runs_per_core_second = 0.0;
  unsigned cores_per_node = 2;
  bool json = false;
};

// The survey flags parsed as `sas survey` would parse them.
SurveyOptions parse_survey_flags(const std::vector<std::string>& flags) {
  SurveyOptions options;
  CLI::App parser{"campaign survey"};
  add_survey_options(parser, options);
  std::vector<std::string> reversed(flags.rbegin(), flags.rend());
  try {
    parser.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw InputError(std::string("campaign: bad survey flags: ") + e.what());
  }
  return options;
}

void plan(const Options& o) {
  SAS_THROW_UNLESS(!o.campaign.empty(), "campaign plan: --campaign FILE is required");
  SAS_THROW_UNLESS(!o.out.empty() || o.runs_per_core_second > 0.0,
                   "campaign plan: --out DIR is required");
  SAS_THROW_UNLESS(std::isfinite(o.runs_per_core_second) && o.runs_per_core_second >= 0.0,
                   "campaign plan: --runs-per-core-second must be > 0, got ",
                   o.runs_per_core_second);
  const CampaignDefinition c = read_campaign(o.campaign);
  SAS_THROW_UNLESS(c.chunks_per_loading <= c.runs_per_loading(), "campaign ", o.campaign,
                   ": chunks_per_loading ", c.chunks_per_loading, " is more than the ",
                   c.runs_per_loading(), " runs of a loading");
  CampaignManifest m;
  m.campaign_path = c.path;
  m.campaign_digest = campaign_digest(c.text);
  m.out = fs::absolute(o.out.empty() ? fs::path(".") : fs::path(o.out)).lexically_normal().string();
  m.loadings = c.loadings;
  m.chunks_per_loading = c.chunks_per_loading;
  m.runs = c.runs();
  const fs::path manifest_path = fs::path(m.out) / "campaign.json";
  if (o.runs_per_core_second == 0.0 && fs::exists(manifest_path)) {
    // Planning again is safe for the same campaign (the chunks done are kept), refused for
    // another one: its chunks would be mixed with this one's.
    const CampaignManifest before = read_campaign_manifest(manifest_path.string());
    SAS_THROW_UNLESS(before.campaign_digest == m.campaign_digest &&
                         before.chunks_per_loading == m.chunks_per_loading,
                     "campaign plan: ", manifest_path.string(), " holds another campaign's plan (",
                     before.campaign_path, "): give another --out");
  }
  // The cost, from a measured rate.
  const double core_hours = o.runs_per_core_second > 0.0
                                ? static_cast<double>(m.runs) / o.runs_per_core_second / 3600.0
                                : std::nan("");
  if (o.runs_per_core_second == 0.0) {
    for (std::size_t l = 0; l < m.loadings.size(); ++l) {
      const fs::path dir = fs::path(m.out) / m.loadings[l];
      fs::create_directories(dir);
      const std::vector<std::string> flags =
          campaign_survey_arguments(c, m.loadings[l], dir.string());
      const std::size_t chunks =
          write_survey_manifest(parse_survey_flags(flags), flags,
                                static_cast<int>(m.chunks_per_loading), m.survey_manifest(l));
      SAS_DEMAND(chunks == m.chunks_per_loading);
    }
    write_campaign_manifest(manifest_path.string(), m);
  }
  const auto nodes = [&](double n) { return core_hours / (n * o.cores_per_node); };
  if (o.json) {
    io::JsonObject json;
    json.set("campaign", c.name)
        .set("manifest", o.runs_per_core_second == 0.0 ? manifest_path.string() : std::string())
        .set("loadings", static_cast<double>(m.loadings.size()))
        .set("sea_states", static_cast<double>(c.sea_states()))
        .set("headings", static_cast<double>(c.heading_values.size()))
        .set("speeds", static_cast<double>(c.speed_values.size()))
        .set("realisations", static_cast<double>(c.realisations))
        .set("runs", static_cast<double>(m.runs))
        .set("chunks", static_cast<double>(m.chunks()))
        .set("headings_mirrored", c.headings_mirrored);
    if (o.runs_per_core_second > 0.0)
      json.set("runs_per_core_second", o.runs_per_core_second)
          .set("core_hours", core_hours)
          .set("cores_per_node", static_cast<double>(o.cores_per_node))
          .set("hours_on_10_nodes", nodes(10.0))
          .set("hours_on_100_nodes", nodes(100.0));
    std::cout << json.to_string() << '\n';
    return;
  }
  std::printf(
      "Campaign %s: %zu loadings x %zu sea states x %zu headings%s x %zu speeds x %u "
      "realisations = %zu runs in %zu chunks\n",
      c.name.c_str(), m.loadings.size(), c.sea_states(), c.heading_values.size(),
      c.headings_mirrored ? " (0-180 deg, mirrored)" : "", c.speed_values.size(), c.realisations,
      m.runs, m.chunks());
  if (o.runs_per_core_second > 0.0)
    std::printf(
        "  at %.3g runs per core-second: %.1f core-hours; %.2f h on 10 nodes, %.2f h on "
        "100 nodes of %u cores\n",
        o.runs_per_core_second, core_hours, nodes(10.0), nodes(100.0), o.cores_per_node);
  else
    std::printf("  manifest: %s\n  run: sas campaign run --manifest %s [--index 0..%zu]\n",
                manifest_path.c_str(), manifest_path.c_str(), m.chunks() - 1);
}

std::optional<std::size_t> requested_index(const Options& o, std::size_t chunks) {
  long long index = -1;
  if (o.index) {
    index = *o.index;
  } else {
    index = scheduler_task_index();
    if (index < 0) return std::nullopt;  // every chunk, here
  }
  SAS_THROW_UNLESS(index >= 0 && static_cast<std::size_t>(index) < chunks,
                   "campaign run: --index must be within 0..", chunks - 1, ", got ", index);
  return static_cast<std::size_t>(index);
}

std::size_t chunks_done(const CampaignManifest& m) {
  std::size_t done = 0;
  for (std::size_t l = 0; l < m.loadings.size(); ++l)
    for (const bool finished : finished_chunks(m.survey_manifest(l))) done += finished ? 1 : 0;
  return done;
}

void run_one_chunk(const CampaignManifest& m, std::size_t index, unsigned threads) {
  const std::size_t loading = index / m.chunks_per_loading;
  ClusterOptions cluster;
  cluster.manifest = m.survey_manifest(loading);
  cluster.index = static_cast<long long>(index % m.chunks_per_loading);
  SurveyOptions survey;
  survey.threads = threads;
  std::fprintf(stderr, "sas: campaign chunk %zu of %zu: loading %s, survey chunk %lld\n", index,
               m.chunks(), m.loadings[loading].c_str(), *cluster.index);
  run_chunk(survey, cluster);
}

void run(const Options& o) {
  SAS_THROW_UNLESS(!o.manifest.empty(), "campaign run: --manifest FILE is required");
  const CampaignManifest m = read_campaign_manifest(o.manifest);
  check_campaign_unchanged(m, o.manifest);
  if (const std::optional<std::size_t> index = requested_index(o, m.chunks())) {
    run_one_chunk(m, *index, o.threads);
    return;
  }
  // Every chunk here, in order; finished ones are skipped, a cut-off one continues.
  const std::size_t runs_per_chunk = m.runs / m.chunks();
  const std::size_t done_before = chunks_done(m);
  const auto start = std::chrono::steady_clock::now();
  std::size_t ran = 0;
  for (std::size_t index = 0; index < m.chunks(); ++index) {
    const std::size_t loading = index / m.chunks_per_loading;
    if (finished_chunks(m.survey_manifest(loading))[index % m.chunks_per_loading]) continue;
    run_one_chunk(m, index, o.threads);
    ++ran;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t done = done_before + ran;
    const double rate = static_cast<double>(ran * runs_per_chunk) / std::max(elapsed, 1e-9);
    const double left_s = static_cast<double>((m.chunks() - done) * runs_per_chunk) / rate;
    std::fprintf(stderr, "sas: campaign: %zu of %zu chunks done, %.2f runs/s, about %.0f s left\n",
                 done, m.chunks(), rate, left_s);
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    io::JsonObject json;
    json.set("chunks", static_cast<double>(m.chunks()))
        .set("chunks_this_session", static_cast<double>(ran))
        .set("chunks_resumed", static_cast<double>(done_before))
        .set("elapsed_s", elapsed)
        .set("runs_per_second",
             ran > 0 ? static_cast<double>(ran * runs_per_chunk) / elapsed : 0.0);
    std::cout << json.to_string() << '\n';
  }
}

void merge(const Options& o) {
  SAS_THROW_UNLESS(!o.manifest.empty(), "campaign merge: --manifest FILE is required");
  SAS_THROW_UNLESS(!o.out.empty(), "campaign merge: --out FILE.pb is required");
  const CampaignManifest m = read_campaign_manifest(o.manifest);
  check_campaign_unchanged(m, o.manifest);
  const CampaignMergeResult result = merge_campaign(m, read_campaign(m.campaign_path), o.out);
  if (o.json) {
    io::JsonObject json;
    json.set("database", o.out)
        .set("loadings", static_cast<double>(m.loadings.size()))
        .set("polars", static_cast<double>(result.polars))
        .set("runs", static_cast<double>(result.runs))
        .set("cells_without_result", static_cast<double>(result.cells_without_result))
        .set("max_roll_deg", result.max_roll_deg);
    std::cout << json.to_string() << '\n';
    return;
  }
  std::printf(
      "Campaign database %s: %zu loadings, %zu polars from %zu runs, largest roll %.2f "
      "deg, %zu cells without a result\n",
      o.out.c_str(), m.loadings.size(), result.polars, result.runs, result.max_roll_deg,
      result.cells_without_result);
}

}  // namespace campaign_command

void register_campaign(CLI::App& app) {
  using namespace campaign_command;
  auto o = std::make_shared<Options>();
  CLI::App* c =
      app.add_subcommand("campaign",
                         "polar campaigns: plan into survey chunks, run, resume and merge into one "
                         "polar database for every sea state and loading");
  c->require_subcommand(1);
  CLI::App* p = c->add_subcommand("plan", "expand a campaign into survey chunks (a manifest)");
  p->add_option("--campaign", o->campaign, "campaign definition (protobuf text)")->required();
  p->add_option("--out", o->out, "directory for the manifests and the chunks' results");
  p->add_option("--runs-per-core-second", o->runs_per_core_second,
                "estimate the cost at this measured rate instead of planning");
  p->add_option("--cores-per-node", o->cores_per_node,
                "cores of a node for the estimate (default 2)");
  p->add_flag("--json", o->json, "print one JSON object");
  p->callback([o] { plan(*o); });
  CLI::App* r = c->add_subcommand("run", "run one chunk (--index) or every chunk here");
  r->add_option("--manifest", o->manifest, "DIR/campaign.json of sas campaign plan")->required();
  r->add_option("--index", o->index,
                "chunk 0..chunks-1 (default $SLURM_ARRAY_TASK_ID or $JOB_COMPLETION_INDEX, "
                "else every chunk)");
  r->add_option("--threads", o->threads, "worker threads (default: every core)");
  r->add_flag("--json", o->json, "print one JSON object");
  r->callback([o] { run(*o); });
  CLI::App* m = c->add_subcommand("merge", "merge the finished chunks into one polar database");
  m->add_option("--manifest", o->manifest, "DIR/campaign.json of sas campaign plan")->required();
  m->add_option("--out", o->out, "the campaign polar database to write (.pb)")->required();
  m->add_flag("--json", o->json, "print one JSON object");
  m->callback([o] { merge(*o); });
}

}  // namespace sas::cli
