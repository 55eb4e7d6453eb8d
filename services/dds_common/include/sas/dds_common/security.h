// DDS Security of a participant (Fast DDS builtin plugins: PKI-DH authentication,
// Access-Permissions access control, AES-GCM-GMAC encryption): the files of its identity and of
// the domain's governance and permissions, applied as the dds.sec.* participant properties.
// The PKI (CAs, certificates, signed documents) is made by deploy/dds/security/make_pki.sh,
// whose README says what signs what.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <filesystem>
#include <string>

namespace sas::dds_common {

struct SecurityOptions {
  std::filesystem::path identity_ca;           // PEM: the CA that signs identity certificates
  std::filesystem::path identity_certificate;  // PEM: this participant's, signed by identity_ca
  std::filesystem::path private_key;           // PEM: the key of identity_certificate
  std::filesystem::path permissions_ca;        // PEM: the CA that signs the two documents below
  std::filesystem::path governance;            // S/MIME signed governance document
  std::filesystem::path permissions;           // S/MIME signed permissions document
};

/// The options of participant `participant` (a folder of `pki_dir` with cert.pem and key.pem)
/// in a PKI folder made by make_pki.sh. Does not check the files (validate_security does).
SecurityOptions security_from_pki_dir(const std::filesystem::path& pki_dir,
                                      const std::string& participant);

/// Throws sas::InputError naming the field and the path when a path is empty or not a
/// readable regular file.
void validate_security(const SecurityOptions& security);

/// Validates `security`, then sets the dds.sec.* properties of the builtin plugins in `qos`
/// (replacing earlier ones). Throws sas::InputError as validate_security.
void apply_security(const SecurityOptions& security,
                    eprosima::fastdds::dds::DomainParticipantQos& qos);

/// True when `qos` carries the authentication plugin property (apply_security ran).
bool has_security(const eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace sas::dds_common
