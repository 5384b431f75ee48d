// Options every taugait subcommand shares: DDS profile and domain, logging.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include <taugait/dds/options.hpp>

namespace taugait::cli {

struct CommonOptions {
  dds::DdsOptions dds;
  std::string log_level = "info";
  std::string robot;  // --robot: exported as TAUGAIT_ROBOT once parsed (config::ConfigSet reads it)
};

// Adds --dds-profile, --dds-profiles, --domain, --robot and --log-level to `app`, with defaults from
// the environment (TAUGAIT_DDS_PROFILE, TAUGAIT_DDS_PROFILES_FILE, TAUGAIT_DOMAIN, TAUGAIT_LOG_LEVEL).
void add_common_options(CLI::App& app, CommonOptions& options);

// Puts one check on every number option of `app` and its subcommands (call it after they are all
// added): a floating-point option refuses NaN and infinities, an unsigned one a negative number.
// CLI11's range checks compare, and every comparison with NaN is false, so without this
// `--duration nan` would pass and run for ever; and "-1" would wrap to 2^64 - 1.
void add_number_checks(CLI::App& app);

}  // namespace taugait::cli
