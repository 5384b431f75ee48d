// Checks a DDS Security directory the way the plugins will, but says why (`taugait security
// check DIR`, and before a secured participant is created): each identity certificate is signed
// by the directory's CA, in its validity period, and matches its private key; the governance and
// permissions documents carry valid S/MIME signatures of that CA; and each identity's grant in the
// permissions says what it may publish and subscribe. Nothing here changes the files.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace taugait::dds {

struct IdentityReport {
  std::string role;                             // from <role>.cert.pem
  std::string subject;                          // RFC 2253, e.g. CN=taugait sim,OU=sim,O=taugait,C=CL
  std::string valid_until;                      // notAfter, as OpenSSL prints it
  std::vector<std::string> publish, subscribe;  // topics of its grant's allow rules
  std::vector<std::string> problems;            // empty = usable
};

struct SecurityReport {
  bool ca_key_present = false;        // a participant must refuse such a directory
  std::vector<std::string> problems;  // of the directory as a whole (CA, governance, permissions)
  std::vector<IdentityReport> identities;
  bool ok() const;
};

SecurityReport check_security_dir(const std::filesystem::path& dir);
// DdsError naming the file and the reason when `role`'s identity in `dir` cannot work.
void require_usable_identity(const std::filesystem::path& dir, const std::string& role);

}  // namespace taugait::dds
