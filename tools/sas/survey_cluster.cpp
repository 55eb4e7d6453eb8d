#include "survey_cluster.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "chunk_lock.h"
#include "sas/core/check.h"
#include "sas/io/json_object.h"
#include "sas/survey/survey_runner.h"
#include "survey_report.h"
#include "survey_session.h"

namespace sas::cli {

namespace survey_cluster {

namespace fs = std::filesystem;

constexpr const char* kManifestSchema = "sas.survey.manifest.v1";
constexpr int kInterruptedExit = 130;

struct Manifest {
  std::vector<std::string> arguments;
  std::size_t runs = 0;
  std::size_t chunks = 0;
  fs::path out;
};

// Flags whose value is a path: made absolute, so that a node with another working directory
// finds the same files.
const std::set<std::string> kPathFlags{"--vessel", "--hull", "--db", "--damping-table", "--out"};
// Flags of this invocation only, left out of the manifest.
const std::set<std::string> kDroppedFlags{"--write-manifest", "--chunks", "--json", "--resume"};

std::vector<std::string> manifest_arguments(const std::vector<std::string>& tokens) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::string flag = tokens[i], value;
    bool joined = false;
    if (const std::size_t eq = flag.find('=');
        flag.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
      joined = true;
    }
    const bool takes_value = flag == "--write-manifest" || flag == "--chunks";
    if (kDroppedFlags.contains(flag)) {
      if (takes_value && !joined) ++i;
      continue;
    }
    if (kPathFlags.contains(flag)) {
      if (!joined) {
        SAS_THROW_UNLESS(i + 1 < tokens.size(), "survey: ", flag, " needs a value");
        value = tokens[++i];
      }
      out.push_back(flag);
      out.push_back(fs::absolute(value).lexically_normal().string());
      continue;
    }
    out.push_back(tokens[i]);
  }
  return out;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  SAS_THROW_UNLESS(in.good(), "survey: cannot read the manifest ", path.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Manifest read_manifest(const fs::path& path) {
  google::protobuf::Struct json;
  SAS_THROW_UNLESS(google::protobuf::util::JsonStringToMessage(read_text(path), &json).ok(),
                   "survey: the manifest ", path.string(), " is not JSON");
  const auto& fields = json.fields();
  const auto field = [&](const char* key) -> const google::protobuf::Value& {
    const auto it = fields.find(key);
    SAS_THROW_UNLESS(it != fields.end(), "survey: the manifest ", path.string(), " has no '", key,
                     "'");
    return it->second;
  };
  SAS_THROW_UNLESS(field("schema").string_value() == kManifestSchema, "survey: the manifest ",
                   path.string(), " has schema '", field("schema").string_value(), "', expected ",
                   kManifestSchema);
  Manifest m;
  for (const google::protobuf::Value& v : field("arguments").list_value().values())
    m.arguments.push_back(v.string_value());
  m.runs = static_cast<std::size_t>(field("runs").number_value());
  m.chunks = static_cast<std::size_t>(field("chunks").number_value());
  m.out = field("out").string_value();
  SAS_THROW_UNLESS(m.chunks >= 1 && !m.out.empty(), "survey: the manifest ", path.string(),
                   " has no chunks or no out directory");
  return m;
}

// The survey flags of a manifest, parsed as the command line would be.
SurveyOptions manifest_survey_options(const Manifest& m, const fs::path& path) {
  SurveyOptions options;
  CLI::App parser{"survey manifest"};
  add_survey_options(parser, options);
  std::vector<std::string> reversed(m.arguments.rbegin(), m.arguments.rend());
  try {
    parser.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw InputError("survey: the manifest " + path.string() + " holds bad flags: " + e.what());
  }
  return options;
}

fs::path chunk_path(const fs::path& out, std::size_t chunk) {
  char name[64];
  std::snprintf(name, sizeof name, "chunk_%05zu.csv", chunk);
  return out / "chunks" / name;
}

std::vector<std::size_t> chunk_runs(std::size_t runs, std::size_t chunks, std::size_t chunk) {
  std::vector<std::size_t> indices;
  for (std::size_t index = chunk; index < runs; index += chunks) indices.push_back(index);
  return indices;
}

std::size_t chunk_index(const ClusterOptions& o, std::size_t chunks) {
  long long index = -1;
  if (o.index) {
    index = *o.index;
  } else {
    index = scheduler_task_index();
    SAS_THROW_UNLESS(index >= 0,
                     "survey: --manifest needs --index (or $SLURM_ARRAY_TASK_ID or "
                     "$JOB_COMPLETION_INDEX)");
  }
  SAS_THROW_UNLESS(index >= 0 && static_cast<std::size_t>(index) < chunks,
                   "survey: --index must be within 0..", chunks - 1, ", got ", index);
  return static_cast<std::size_t>(index);
}

}  // namespace survey_cluster

long long scheduler_task_index() {
  for (const char* variable : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"})
    if (const char* value = std::getenv(variable); value && *value) return std::atoll(value);
  return -1;
}

CLI::App* add_cluster_options(CLI::App& survey, ClusterOptions& o) {
  survey.add_option("--write-manifest", o.write_manifest,
                    "write a manifest (JSON) splitting the survey into --chunks chunks; runs "
                    "nothing");
  survey.add_option("--chunks", o.chunks, "chunks of --write-manifest")->check(CLI::PositiveNumber);
  survey.add_option("--manifest", o.manifest, "run one chunk of this manifest (with --index)");
  survey.add_option("--index", o.index,
                    "chunk to run, 0..chunks-1 (default $SLURM_ARRAY_TASK_ID or "
                    "$JOB_COMPLETION_INDEX)");
  CLI::App* merge =
      survey.add_subcommand("merge", "merge the chunks of a manifest into report.csv and polar.pb");
  merge->add_option("--manifest", o.merge_manifest, "the manifest")->required();
  merge->add_option("--out", o.merge_out,
                    "directory for report.csv and polar.pb "
                    "(default: the manifest's)");
  merge->add_flag("--json", o.merge_json, "print one JSON object");
  return merge;
}

std::size_t write_survey_manifest(const SurveyOptions& survey_options,
                                  const std::vector<std::string>& survey_flags, int chunks_wanted,
                                  const std::string& manifest_path) {
  using namespace survey_cluster;
  SAS_THROW_UNLESS(chunks_wanted >= 1, "survey: --write-manifest needs --chunks N (N >= 1)");
  SAS_THROW_UNLESS(!survey_options.out.empty(), "survey: --out DIR is required");
  const survey::SurveySpec spec = survey_spec(survey_options);
  // The vessel and database are loaded here so that a bad one fails now, not on every node.
  survey::check_survey(load_survey_inputs(survey_options)->context, spec, "survey");
  const std::size_t chunks = std::min<std::size_t>(static_cast<std::size_t>(chunks_wanted),
                                                   std::max<std::size_t>(spec.run_count(), 1));
  const std::vector<std::string> arguments = manifest_arguments(survey_flags);
  std::string list = "[";
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    // JSON string: the flags hold no control characters; quotes and backslashes are escaped.
    std::string escaped;
    for (const char ch : arguments[i]) {
      if (ch == '"' || ch == '\\') escaped += '\\';
      escaped += ch;
    }
    list += (i ? ",\"" : "\"") + escaped + "\"";
  }
  list += "]";
  const fs::path out = fs::absolute(survey_options.out).lexically_normal();
  io::JsonObject json;
  json.set("schema", kManifestSchema)
      .set("runs", static_cast<double>(spec.run_count()))
      .set("chunks", static_cast<double>(chunks))
      .set("out", out.string());
  // JsonObject has no list of strings: the list is spliced in before the closing brace.
  std::string text = json.to_string();
  text.insert(text.rfind('}'), ",\"arguments\":" + list);
  const fs::path path = manifest_path;
  {
    std::ofstream file(path);
    SAS_THROW_UNLESS(file.good(), "survey: cannot write --write-manifest ", path.string());
    file << text << '\n';
    SAS_THROW_UNLESS(file.good(), "survey: writing ", path.string(), " failed");
  }
  return chunks;
}

void write_manifest(const SurveyOptions& survey_options, const ClusterOptions& o) {
  const std::size_t chunks =
      write_survey_manifest(survey_options, survey_arguments(), o.chunks, o.write_manifest);
  const survey::SurveySpec spec = survey_spec(survey_options);
  const std::filesystem::path out =
      std::filesystem::absolute(survey_options.out).lexically_normal();
  const std::filesystem::path& path = o.write_manifest;
  if (survey_options.json) {
    io::JsonObject summary;
    summary.set("manifest", path.string())
        .set("runs", static_cast<double>(spec.run_count()))
        .set("chunks", static_cast<double>(chunks))
        .set("out", out.string());
    std::cout << summary.to_string() << '\n';
    return;
  }
  std::printf("Manifest %s: %zu runs in %zu chunks, results in %s\n", path.string().c_str(),
              spec.run_count(), chunks, out.string().c_str());
}

void run_chunk(const SurveyOptions& command_options, const ClusterOptions& o) {
  using namespace survey_cluster;
  const fs::path manifest_path = o.manifest;
  const Manifest m = read_manifest(manifest_path);
  SurveyOptions options = manifest_survey_options(m, manifest_path);
  options.threads = command_options.threads;
  const survey::SurveySpec spec = survey_spec(options);
  SAS_THROW_UNLESS(spec.run_count() == m.runs, "survey: the manifest ", manifest_path.string(),
                   " says ", m.runs, " runs, its flags give ", spec.run_count());
  const std::size_t chunk = chunk_index(o, m.chunks);
  const std::vector<std::size_t> indices = chunk_runs(m.runs, m.chunks, chunk);
  const fs::path done_path = chunk_path(m.out, chunk);
  const fs::path partial = done_path.string() + ".partial";
  std::error_code ec;
  fs::create_directories(done_path.parent_path(), ec);
  const ChunkLock lock(done_path.string() + ".lock");  // before reading what is done
  if (fs::exists(done_path)) {
    // Idempotent: a finished chunk is checked, not run again.
    const std::vector<std::size_t> done =
        recorded_runs(spec, read_report(done_path, false), done_path);
    SAS_THROW_UNLESS(survey::pending_runs(m.runs, done).size() == m.runs - indices.size(),
                     "survey: ", done_path.string(), " does not hold the runs of chunk ", chunk);
    std::fprintf(stderr, "sas: chunk %zu is already done (%s)\n", chunk, done_path.c_str());
    return;
  }
  const std::unique_ptr<const SurveyInputs> inputs = load_survey_inputs(options);
  survey::check_survey(inputs->context, spec, "survey");
  std::set<std::size_t> done;
  if (fs::exists(partial) && fs::file_size(partial) > 0)
    for (std::size_t index : recorded_runs(spec, read_report(partial, true), partial))
      done.insert(index);
  std::vector<std::size_t> pending;
  for (std::size_t index : indices)
    if (!done.contains(index)) pending.push_back(index);
  const SessionResult session =
      run_into_report(*inputs, spec, pending, partial, indices.size() - pending.size(),
                      indices.size(), options.threads);
  if (session.interrupted) {
    std::fprintf(stderr,
                 "sas: chunk %zu interrupted; its finished runs are in %s. Run the same command "
                 "again to continue it.\n",
                 chunk, partial.c_str());
    std::exit(kInterruptedExit);
  }
  fs::rename(partial, done_path);
  if (command_options.json) {
    io::JsonObject json;
    json.set("chunk", static_cast<double>(chunk))
        .set("runs", static_cast<double>(indices.size()))
        .set("runs_this_session", static_cast<double>(session.runs_done))
        .set("chunk_csv", done_path.string())
        .set("elapsed_s", session.elapsed_s)
        .set("runs_per_second", session.runs_per_second);
    std::cout << json.to_string() << '\n';
  }
}

MergedSurvey merged_survey(const std::string& manifest_file) {
  using namespace survey_cluster;
  const fs::path manifest_path = manifest_file;
  const Manifest m = read_manifest(manifest_path);
  MergedSurvey merged{manifest_survey_options(m, manifest_path), {}, {}, m.out.string(), m.chunks};
  const survey::SurveySpec& spec = merged.spec = survey_spec(merged.options);
  std::vector<ReportRow>& rows = merged.rows;
  std::string missing;
  for (std::size_t chunk = 0; chunk < m.chunks; ++chunk) {
    const fs::path path = chunk_path(m.out, chunk);
    if (!fs::exists(path)) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(chunk);
      continue;
    }
    std::vector<ReportRow> chunk_rows = read_report(path, false);
    recorded_runs(spec, chunk_rows, path);
    rows.insert(rows.end(), chunk_rows.begin(), chunk_rows.end());
  }
  SAS_THROW_UNLESS(missing.empty(), "survey merge: chunks not finished: ", missing,
                   " (run them with sas survey --manifest ", manifest_path.string(), " --index i)");
  std::sort(rows.begin(), rows.end(),
            [](const ReportRow& a, const ReportRow& b) { return a.index < b.index; });
  rows.erase(std::unique(rows.begin(), rows.end(),
                         [](const ReportRow& a, const ReportRow& b) { return a.index == b.index; }),
             rows.end());
  SAS_THROW_UNLESS(rows.size() == spec.run_count(), "survey merge: the chunks hold ", rows.size(),
                   " of the ", spec.run_count(), " runs");
  return merged;
}

std::vector<bool> finished_chunks(const std::string& manifest_file) {
  using namespace survey_cluster;
  const Manifest m = read_manifest(manifest_file);
  std::vector<bool> done;
  for (std::size_t chunk = 0; chunk < m.chunks; ++chunk)
    done.push_back(fs::exists(chunk_path(m.out, chunk)));
  return done;
}

void merge_chunks(const ClusterOptions& o) {
  using namespace survey_cluster;
  const fs::path manifest_path = o.merge_manifest;
  const Manifest m = read_manifest(manifest_path);
  const MergedSurvey merged = merged_survey(o.merge_manifest);
  const SurveyOptions& options = merged.options;
  const survey::SurveySpec& spec = merged.spec;
  const std::vector<ReportRow>& rows = merged.rows;

  const fs::path out = o.merge_out.empty() ? m.out : fs::path(o.merge_out);
  std::error_code ec;
  fs::create_directories(out, ec);
  const fs::path report = out / "report.csv", polar = out / "polar.pb";
  // The merged report: the chunks' lines in index order, written whole and then renamed.
  {
    std::vector<std::string> lines(spec.run_count());
    for (std::size_t chunk = 0; chunk < m.chunks; ++chunk) {
      std::ifstream in(chunk_path(m.out, chunk));
      std::string line;
      std::getline(in, line);  // header
      while (std::getline(in, line))
        if (const auto index = survey::parse_run_identifier(line.substr(0, line.find(',')));
            index && *index < lines.size() && lines[*index].empty())
          lines[*index] = line;
    }
    const fs::path partial = report.string() + ".partial";
    std::ofstream file(partial);
    SAS_THROW_UNLESS(file.good(), "survey merge: cannot write ", partial.string());
    file << report_header() << '\n';
    for (const std::string& line : lines) file << line << '\n';
    file.close();
    SAS_THROW_UNLESS(file.good(), "survey merge: writing ", partial.string(), " failed");
    fs::rename(partial, report);
  }
  const std::unique_ptr<const SurveyInputs> inputs = load_survey_inputs(options);
  write_survey_polar(*inputs, spec, rows, polar);
  double max_roll = 0.0;
  for (const ReportRow& row : rows)
    if (std::isfinite(row.max_roll_deg)) max_roll = std::max(max_roll, row.max_roll_deg);
  if (o.merge_json) {
    io::JsonObject json;
    json.set("runs", static_cast<double>(rows.size()))
        .set("chunks", static_cast<double>(m.chunks))
        .set("max_roll_deg", max_roll)
        .set("report_csv", report.string())
        .set("polar_db", polar.string());
    std::cout << json.to_string() << '\n';
    return;
  }
  std::printf(
      "Merged %zu chunks: %zu runs, largest roll %.2f deg\n  report: %s\n  polar "
      "database: %s\n",
      m.chunks, rows.size(), max_roll, report.string().c_str(), polar.string().c_str());
}

}  // namespace sas::cli
