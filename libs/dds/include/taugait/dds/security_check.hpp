// Checks a DDS Security directory the way the plugins will, but says why (`taugait security
// check DIR`, and before a secured participant is created): each identity certificate is signed
// by the directory's CA, in its validity period, and matches its private key; the governance and
// permissions documents carry valid S/MIME signatures of that CA; and each identity's grant in the
// permissions says what it may publish and subscribe. With a domain, also that the governance
// and the identity's grant cover that domain and that the grant is valid now (Fast DDS would
// otherwise start the participant silently isolated). A role's private key must not be readable
// by others, and no file in the directory may be the CA's private key, whatever its name. The
// governance must protect every topic's submessages (SIGN or ENCRYPT): the receive-side guard
// relies on it, and data protection SIGN, which Fast DDS 2.9.1 breaks, is refused. Nothing here
// changes the files.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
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
  std::string ca_key_file;            // which file holds it
  std::vector<std::string> problems;  // of the directory as a whole (CA, governance, permissions)
  std::vector<IdentityReport> identities;
  bool ok() const;
};

// The directory a participant of `role` uses: `dir` itself when it holds ca.cert.pem (one role's
// directory, or all-roles), else `dir/<role>` when `dir` is a host directory of role directories
// side by side (make_certs.sh's evolve-host/: evolution, worker, monitor), so each process reads
// its own key and no other. DdsError when such a host directory holds the CA's directory.
std::filesystem::path role_directory(const std::filesystem::path& dir, const std::string& role);

SecurityReport check_security_dir(const std::filesystem::path& dir, std::optional<std::uint32_t> domain = std::nullopt,
                                  std::chrono::system_clock::time_point now = std::chrono::system_clock::now());
// DdsError naming the file and the reason when `role`'s identity in `dir` cannot work on `domain`.
void require_usable_identity(const std::filesystem::path& dir, const std::string& role, std::uint32_t domain);

}  // namespace taugait::dds
