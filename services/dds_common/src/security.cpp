#include "sas/dds_common/security.h"

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "sas/core/check.h"

namespace sas::dds_common {

namespace fs = std::filesystem;
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr const char* kAuthPlugin = "dds.sec.auth.plugin";
constexpr const char* kAuthPrefix = "dds.sec.auth.builtin.PKI-DH.";
constexpr const char* kAccessPlugin = "dds.sec.access.plugin";
constexpr const char* kAccessPrefix = "dds.sec.access.builtin.Access-Permissions.";
constexpr const char* kCryptoPlugin = "dds.sec.crypto.plugin";

void check_file(const char* field, const fs::path& path) {
  SAS_THROW_UNLESS(!path.empty(), "DDS security: ", field, " is missing");
  std::error_code error;
  SAS_THROW_UNLESS(fs::is_regular_file(path, error), "DDS security: ", field, ": no such file \"",
                   path.string(), "\"");
  // Fast DDS only logs an unreadable file and then refuses the participant: say it here.
  std::ifstream in(path);
  SAS_THROW_UNLESS(in.good(), "DDS security: ", field, ": cannot read \"", path.string(), "\"");
}

// Fast DDS takes "file://" URIs (PKIDH.cpp: "Unsupported URI format" for "file:/x").
std::string file_uri(const fs::path& path) { return "file://" + fs::absolute(path).string(); }

void set_property(dds::DomainParticipantQos& qos, const std::string& name,
                  const std::string& value) {
  auto& properties = qos.properties().properties();
  for (auto& property : properties) {
    if (property.name() == name) {
      property.value(value);
      return;
    }
  }
  properties.emplace_back(name, value);
}

}  // namespace

SecurityOptions security_from_pki_dir(const fs::path& pki_dir, const std::string& participant) {
  SecurityOptions security;
  security.identity_ca = pki_dir / "identity_ca.pem";
  security.identity_certificate = pki_dir / participant / "cert.pem";
  security.private_key = pki_dir / participant / "key.pem";
  security.permissions_ca = pki_dir / "permissions_ca.pem";
  security.governance = pki_dir / "governance.p7s";
  security.permissions = pki_dir / "permissions.p7s";
  return security;
}

void validate_security(const SecurityOptions& security) {
  check_file("identity_ca", security.identity_ca);
  check_file("identity_certificate", security.identity_certificate);
  check_file("private_key", security.private_key);
  check_file("permissions_ca", security.permissions_ca);
  check_file("governance", security.governance);
  check_file("permissions", security.permissions);
}

void apply_security(const SecurityOptions& security, dds::DomainParticipantQos& qos) {
  validate_security(security);
  const std::string auth = kAuthPrefix;
  const std::string access = kAccessPrefix;
  const std::vector<std::pair<std::string, std::string>> properties = {
      {kAuthPlugin, "builtin.PKI-DH"},
      {auth + "identity_ca", file_uri(security.identity_ca)},
      {auth + "identity_certificate", file_uri(security.identity_certificate)},
      {auth + "private_key", file_uri(security.private_key)},
      {kAccessPlugin, "builtin.Access-Permissions"},
      {access + "permissions_ca", file_uri(security.permissions_ca)},
      {access + "governance", file_uri(security.governance)},
      {access + "permissions", file_uri(security.permissions)},
      {kCryptoPlugin, "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : properties) set_property(qos, name, value);
}

bool has_security(const dds::DomainParticipantQos& qos) {
  for (const auto& property : qos.properties().properties()) {
    if (property.name() == kAuthPlugin) return true;
  }
  return false;
}

}  // namespace sas::dds_common
