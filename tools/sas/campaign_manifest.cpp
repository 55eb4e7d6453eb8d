#include "campaign_manifest.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sas/core/check.h"
#include "sas/io/json_object.h"
#include "sas/io/text_proto.h"

namespace sas::cli {

namespace campaign_manifest {

constexpr const char* kSchema = "sas.campaign.manifest.v1";

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace campaign_manifest

std::string CampaignManifest::survey_manifest(std::size_t loading) const {
  return (std::filesystem::path(out) / loadings.at(loading) / "manifest.json").string();
}

std::string campaign_digest(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

void write_campaign_manifest(const std::string& path, const CampaignManifest& m) {
  using namespace campaign_manifest;
  io::JsonObject json;
  json.set("schema", kSchema)
      .set("campaign", m.campaign_path)
      .set("campaign_digest", m.campaign_digest)
      .set("out", m.out)
      .set("chunks_per_loading", static_cast<double>(m.chunks_per_loading))
      .set("chunks", static_cast<double>(m.chunks()))
      .set("runs", static_cast<double>(m.runs));
  std::string list = "[";
  for (std::size_t i = 0; i < m.loadings.size(); ++i)
    list += (i ? "," : "") + quoted(m.loadings[i]);
  list += "]";
  // JsonObject has no list of strings: spliced in before the closing brace.
  std::string text = json.to_string();
  text.insert(text.rfind('}'), ",\"loadings\":" + list);
  std::ofstream file(path);
  SAS_THROW_UNLESS(file.good(), "campaign: cannot write the manifest ", path);
  file << text << '\n';
  SAS_THROW_UNLESS(file.good(), "campaign: writing the manifest ", path, " failed");
}

CampaignManifest read_campaign_manifest(const std::string& path) {
  using namespace campaign_manifest;
  google::protobuf::Struct json;
  SAS_THROW_UNLESS(
      google::protobuf::util::JsonStringToMessage(io::read_text_file(path, "campaign"), &json).ok(),
      "campaign: the manifest ", path, " is not JSON");
  const auto& fields = json.fields();
  const auto field = [&](const char* key) -> const google::protobuf::Value& {
    const auto it = fields.find(key);
    SAS_THROW_UNLESS(it != fields.end(), "campaign: the manifest ", path, " has no '", key, "'");
    return it->second;
  };
  SAS_THROW_UNLESS(field("schema").string_value() == kSchema, "campaign: the manifest ", path,
                   " has schema '", field("schema").string_value(), "', expected ", kSchema);
  CampaignManifest m;
  m.campaign_path = field("campaign").string_value();
  m.campaign_digest = field("campaign_digest").string_value();
  m.out = field("out").string_value();
  m.chunks_per_loading = static_cast<std::size_t>(field("chunks_per_loading").number_value());
  m.runs = static_cast<std::size_t>(field("runs").number_value());
  for (const google::protobuf::Value& v : field("loadings").list_value().values())
    m.loadings.push_back(v.string_value());
  SAS_THROW_UNLESS(!m.loadings.empty() && m.chunks_per_loading >= 1 && !m.out.empty(),
                   "campaign: the manifest ", path, " has no loadings, chunks or out directory");
  return m;
}

void check_campaign_unchanged(const CampaignManifest& m, const std::string& manifest_path) {
  const std::string digest = campaign_digest(io::read_text_file(m.campaign_path, "campaign"));
  SAS_THROW_UNLESS(digest == m.campaign_digest, "campaign: ", m.campaign_path,
                   " changed since it was planned into ", manifest_path, " (digest ", digest,
                   ", planned ", m.campaign_digest,
                   "): plan it again into another --out, or restore the file");
}

}  // namespace sas::cli
