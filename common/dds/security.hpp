#pragma once
// DDS Security for a participant (DESIGN.md section 5): Fast DDS's built-in plugins,
// authentication by certificate (builtin.PKI-DH), access control by signed governance and
// permissions (builtin.Access-Permissions) and encryption (builtin.AES-GCM-GMAC), configured
// through the participant's properties. Off unless a security folder is given.
//
// A security folder has the layout deploy/security/make-test-pki.sh writes:
//   identity_ca_cert.pem     the CA that signs every participant's identity certificate
//   permissions_ca_cert.pem  the CA that signs governance and permissions (a DIFFERENT CA:
//                            Fast DDS 2.9.1 lacks the fix for CVE-2023-24010)
//   governance.smime         the domain's rules, signed by the permissions CA
//   permissions.smime        one grant per identity, signed by the permissions CA
//   <identity>_cert.pem, <identity>_key.pem   one pair per identity (service name)
#include <string>

#include <fastdds/rtps/attributes/PropertyPolicy.h>

namespace usv::dds {

struct SecurityOptions {
  /// Security folder; empty: security off (plain DDS).
  std::string dir{};
  /// Whose certificate and key to present; empty: the participant's name.
  std::string identity{};
};

/// The security folder to use when none is given: $USV_SECURITY_DIR, or "" (security off).
std::string default_security_dir();

/// The files one identity of a security folder needs (absolute paths).
struct SecurityFiles {
  std::string identity_ca, certificate, private_key, permissions_ca, governance, permissions;
};

/// The files of `identity` in `dir`. DdsError naming the first file that is missing.
SecurityFiles security_files(const std::string& dir, const std::string& identity);

/// Adds the properties that turn on authentication, access control and encryption with the
/// files of `identity` in `dir` (see security_files()).
void add_security_properties(const std::string& dir, const std::string& identity,
                             eprosima::fastrtps::rtps::PropertyPolicy& properties);

}  // namespace usv::dds
