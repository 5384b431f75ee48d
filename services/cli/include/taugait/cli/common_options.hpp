// Options every taugait subcommand shares: DDS profile and domain, logging.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include <taugait/dds/options.hpp>

namespace taugait::cli {

struct CommonOptions {
  dds::DdsOptions dds;
  std::string log_level = "info";
};

// Adds --dds-profile, --dds-profiles, --domain and --log-level to `app`, with defaults from
// the environment (TAUGAIT_DDS_PROFILE, TAUGAIT_DDS_PROFILES_FILE, TAUGAIT_DOMAIN, TAUGAIT_LOG_LEVEL).
void add_common_options(CLI::App& app, CommonOptions& options);

}  // namespace taugait::cli
