// The DDS Security options (sas/dds_common/security.h) and the service configuration's
// dds.security and durable_state sections: the dds.sec.* properties Fast DDS's builtin plugins
// read, file: URIs of absolute paths, and errors that name the field and the value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "sas/core/check.h"
#include "sas/dds_common/security.h"
#include "sas/roll_advisor/service_config.h"

namespace {

namespace fs = std::filesystem;
namespace dc = sas::dds_common;

// A folder laid out as make_pki.sh lays it out, with placeholder files.
fs::path fake_pki() {
  const fs::path dir = fs::temp_directory_path() / ("sas_fake_pki_" + std::to_string(getpid()));
  fs::create_directories(dir / "roll_advisor");
  for (const char* name : {"identity_ca.pem", "permissions_ca.pem", "governance.p7s",
                           "permissions.p7s", "roll_advisor/cert.pem", "roll_advisor/key.pem"}) {
    std::ofstream(dir / name) << "placeholder\n";
  }
  return dir;
}

std::map<std::string, std::string> properties(
    const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  std::map<std::string, std::string> out;
  for (const auto& property : qos.properties().properties())
    out[property.name()] = property.value();
  return out;
}

TEST(SecurityOptions, SetTheBuiltinPluginPropertiesWithFileUris) {
  const fs::path pki = fake_pki();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  EXPECT_FALSE(dc::has_security(qos));
  const std::size_t before = qos.properties().properties().size();  // Fast DDS defaults
  dc::apply_security(dc::security_from_pki_dir(pki, "roll_advisor"), qos);
  EXPECT_TRUE(dc::has_security(qos));
  const auto values = properties(qos);
  EXPECT_EQ(values.at("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(values.at("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(values.at("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  EXPECT_EQ(values.at("dds.sec.auth.builtin.PKI-DH.identity_ca"),
            "file://" + (pki / "identity_ca.pem").string());
  EXPECT_EQ(values.at("dds.sec.auth.builtin.PKI-DH.identity_certificate"),
            "file://" + (pki / "roll_advisor" / "cert.pem").string());
  EXPECT_EQ(values.at("dds.sec.auth.builtin.PKI-DH.private_key"),
            "file://" + (pki / "roll_advisor" / "key.pem").string());
  EXPECT_EQ(values.at("dds.sec.access.builtin.Access-Permissions.permissions_ca"),
            "file://" + (pki / "permissions_ca.pem").string());
  EXPECT_EQ(values.at("dds.sec.access.builtin.Access-Permissions.governance"),
            "file://" + (pki / "governance.p7s").string());
  EXPECT_EQ(values.at("dds.sec.access.builtin.Access-Permissions.permissions"),
            "file://" + (pki / "permissions.p7s").string());
  EXPECT_EQ(qos.properties().properties().size(), before + 9);
  // Applied twice: replaced, not duplicated.
  dc::apply_security(dc::security_from_pki_dir(pki, "roll_advisor"), qos);
  EXPECT_EQ(qos.properties().properties().size(), before + 9);
}

TEST(SecurityOptions, AMissingFileIsNamedByFieldAndPath) {
  dc::SecurityOptions options = dc::security_from_pki_dir(fake_pki(), "roll_advisor");
  options.permissions = "/nonexistent/permissions.p7s";
  eprosima::fastdds::dds::DomainParticipantQos qos;
  try {
    dc::apply_security(options, qos);
    FAIL() << "no error";
  } catch (const sas::InputError& error) {
    EXPECT_STREQ(error.what(),
                 "DDS security: permissions: no such file \"/nonexistent/permissions.p7s\"");
  }
  EXPECT_FALSE(dc::has_security(qos));
}

std::string config_text(const std::string& extra_dds, const std::string& extra) {
  return "schema_version: 1\nservice_name: \"roll_advisor\"\n"
         "vessel_path: \"../vessels/c11\"\ninitial_loading_condition: \"LC1\"\n"
         "dds { domain_id: 3 transport: UDP_LOOPBACK nav_deadline_s: 1 " +
         extra_dds +
         " }\n"
         "risk { roll_thresholds_deg: [15, 25] horizon_s: 600 ensemble_size: 4 "
         "evaluation_budget_s: 10 }\n"
         "staleness { nav_s: 5 wave_spectrum_s: 600 loading_s: 86400 max_future_s: 2 }\n"
         "triggers { heading_change_deg: 5 speed_change_kn: 1 }\n"
         "worker_threads: 1\nhealth_period_s: 1\n" +
         extra;
}

sas::roll_advisor::ServiceConfig parse(const std::string& text) {
  return sas::roll_advisor::parse_service_config(text, "test.pbtxt",
                                                 fs::path(SAS_SOURCE_DIR) / "config" / "service");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const sas::InputError& error) {
    return error.what();
  }
  return "";
}

TEST(SecurityOptions, ServiceConfigSecuritySectionResolvesEveryFile) {
  const fs::path pki = fake_pki();
  const std::string p = pki.string();
  const std::string security =
      "security { identity_ca: \"" + p + "/identity_ca.pem\" " + "identity_certificate: \"" + p +
      "/roll_advisor/cert.pem\" " + "private_key: \"" + p + "/roll_advisor/key.pem\" " +
      "permissions_ca: \"" + p + "/permissions_ca.pem\" " + "governance: \"" + p +
      "/governance.p7s\" " + "permissions: \"" + p + "/permissions.p7s\" }";
  const sas::roll_advisor::ServiceConfig config = parse(config_text(security, ""));
  ASSERT_TRUE(config.security.has_value());
  EXPECT_EQ(config.security->private_key, pki / "roll_advisor" / "key.pem");
  EXPECT_EQ(config.security->governance, pki / "governance.p7s");
  EXPECT_FALSE(parse(config_text("", "")).security.has_value());

  // A missing field and a missing file are named.
  EXPECT_NE(error_of(config_text("security { identity_ca: \"" + p + "/identity_ca.pem\" }", ""))
                .find("test.pbtxt: dds.security.identity_certificate is missing"),
            std::string::npos);
  std::string wrong = security;
  wrong.replace(wrong.find("/permissions.p7s"), std::string("/permissions.p7s").size(),
                "/nope.p7s");
  EXPECT_NE(error_of(config_text(wrong, ""))
                .find("dds.security.permissions: no such file " + p + "/nope.p7s"),
            std::string::npos)
      << error_of(config_text(wrong, ""));
}

TEST(SecurityOptions, ServiceConfigDurableStateSection) {
  const fs::path dir = fs::temp_directory_path();
  const sas::roll_advisor::ServiceConfig config =
      parse(config_text("", "durable_state { path: \"" + (dir / "ra.state").string() +
                                "\" min_write_interval_s: 5 }\n"));
  EXPECT_EQ(config.durable_state_path, dir / "ra.state");
  EXPECT_EQ(config.durable_state_min_write_interval_s, 5.0);
  EXPECT_TRUE(parse(config_text("", "")).durable_state_path.empty());
  EXPECT_NE(error_of(config_text("",
                                 "durable_state { path: \"/nonexistent/dir/ra.state\" "
                                 "min_write_interval_s: 5 }\n"))
                .find("durable_state.path: no such folder /nonexistent/dir"),
            std::string::npos);
  EXPECT_NE(error_of(config_text("",
                                 "durable_state { path: \"x.state\" "
                                 "min_write_interval_s: 0.01 }\n"))
                .find("durable_state.min_write_interval_s must be in [0.1, 3600] s, got 0.01"),
            std::string::npos);
  EXPECT_NE(error_of(config_text("", "durable_state { path: \"x.state\" }\n"))
                .find("durable_state.min_write_interval_s is missing"),
            std::string::npos);
}

}  // namespace
