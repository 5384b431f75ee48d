// How a process picks its DDS setup: profile by name, optional extra profiles file, domain.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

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
  // SUPER_CLIENTs instead of CLIENTs (reference/dds.md 1.3).
  bool monitor = false;
};

// Defaults overridden by TAUGAIT_DDS_PROFILE, TAUGAIT_DDS_PROFILES_FILE and TAUGAIT_DOMAIN.
// A malformed TAUGAIT_DOMAIN is a DdsError.
DdsOptions options_from_environment();

}  // namespace taugait::dds
