#include "dds/security.hpp"

#include <cstdlib>
#include <filesystem>

#include "dds/error.hpp"

namespace usv::dds {

std::string default_security_dir() {
  const char* from_env = std::getenv("USV_SECURITY_DIR");
  return from_env != nullptr ? std::string(from_env) : std::string();
}

SecurityFiles security_files(const std::string& dir, const std::string& identity) {
  if (identity.empty()) throw DdsError("DDS Security needs an identity name");
  const std::filesystem::path base = std::filesystem::absolute(dir);
  auto file = [&](const std::string& name) {
    const std::filesystem::path path = base / name;
    if (!std::filesystem::is_regular_file(path)) {
      throw DdsError("DDS Security: '" + path.string() + "' (for identity '" + identity +
                     "') does not exist; make the material with deploy/security/make-test-pki.sh");
    }
    return path.string();
  };
  SecurityFiles f;
  f.identity_ca = file("identity_ca_cert.pem");
  f.certificate = file(identity + "_cert.pem");
  f.private_key = file(identity + "_key.pem");
  f.permissions_ca = file("permissions_ca_cert.pem");
  f.governance = file("governance.smime");
  f.permissions = file("permissions.smime");
  return f;
}

void add_security_properties(const std::string& dir, const std::string& identity,
                             eprosima::fastrtps::rtps::PropertyPolicy& properties) {
  const SecurityFiles f = security_files(dir, identity);
  auto& p = properties.properties();
  auto set = [&p](const std::string& name, const std::string& value) {
    p.emplace_back(name, value);
  };
  // Authentication: the identity CA vouches for every participant's certificate.
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + f.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + f.certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + f.private_key);
  // Access control: governance and permissions signed by the (separate) permissions CA.
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + f.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + f.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + f.permissions);
  // Encryption of what the governance says to protect.
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace usv::dds
