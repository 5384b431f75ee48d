// How a process picks its DDS setup: profile by name, optional extra profiles file, domain.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace taugait::dds {

// Any DDS set-up failure; the message names what is wrong (profile, file, entity).
struct DdsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DdsOptions {
  std::string profile = "loopback";                    // participant profile name
  std::optional<std::filesystem::path> profiles_file;  // loaded on top of the embedded profiles
  std::uint32_t domain = 0;
  std::string participant_name = "taugait";
  // Monitoring tools see every topic: under the discovery-server profile they become
  // SUPER_CLIENTs instead of CLIENTs (docs/dds.md 2).
  bool monitor = false;
  // DDS Security (scripts/make_certs.sh makes the directory): authentication with
  // <dir>/<role>.cert.pem and .key.pem under <dir>/ca.cert.pem, access control with
  // <dir>/governance.smime and <dir>/permissions.smime, AES-GCM-GMAC encryption.
  std::optional<std::filesystem::path> security_dir;
  std::string security_role;      // empty: the component's own (sim, worker, ...; tools: monitor)
  bool require_security = false;  // refuse to open a participant without security_dir
  // Announce the XTypes 1.3 TypeInformation (PID 0x75) of every endpoint. Off by default: Cyclone
  // DDS 0.10 (ROS 2 Humble's rmw_cyclonedds) rejects Fast DDS 2.9's TypeInformation and with it
  // the whole endpoint, so no other vendor would match. The TypeObject (PID 0x72), which
  // taugait's own tools read types from, is sent either way (docs/interoperability.md).
  bool type_information = false;
};

// Defaults overridden by TAUGAIT_DDS_PROFILE, TAUGAIT_DDS_PROFILES_FILE, TAUGAIT_DOMAIN,
// TAUGAIT_SECURITY_DIR, TAUGAIT_SECURITY_ROLE, TAUGAIT_REQUIRE_SECURITY and
// TAUGAIT_DDS_TYPE_INFORMATION. A malformed TAUGAIT_DOMAIN is a DdsError.
DdsOptions options_from_environment();

// The options of one component: its participant name and, unless the user chose one, its
// security role (the permissions grant it publishes under).
DdsOptions for_component(DdsOptions options, std::string participant_name, const std::string& role);

// The `taugait` command-line options that put a child process on the same profile, domain,
// type-information choice and security directory as `options` (each child takes its own role).
std::vector<std::string> command_line_arguments(const DdsOptions& options);

}  // namespace taugait::dds
