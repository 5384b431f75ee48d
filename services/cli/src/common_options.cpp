#include <taugait/cli/common_options.hpp>

#include <cmath>
#include <cstdlib>

namespace taugait::cli {

void add_number_checks(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && *end == '\0' && !std::isfinite(v)) return "'" + text + "' is not a finite number";
        return "";
      },
      "", "finite");
  const CLI::Validator not_negative(
      [](std::string& text) -> std::string {
        const auto first = text.find_first_not_of(" \t");
        if (first != std::string::npos && text[first] == '-') return "'" + text + "' is negative";
        return "";
      },
      "", "not negative");
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    if (type.starts_with("FLOAT")) option->check(finite);
    if (type.starts_with("UINT")) option->check(not_negative);
  }
  for (CLI::App* sub : app.get_subcommands({})) add_number_checks(*sub);
}

void add_common_options(CLI::App& app, CommonOptions& o) {
  o.dds = dds::options_from_environment();
  if (const char* l = std::getenv("TAUGAIT_LOG_LEVEL"); l && *l) o.log_level = l;
  app.add_option("--dds-profile", o.dds.profile,
                 "Fast DDS participant profile: loopback, lan, discovery-server or one of --dds-profiles "
                 "[env TAUGAIT_DDS_PROFILE]")
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--dds-profiles", [&o](const std::string& f) { o.dds.profiles_file = f; },
         "Extra Fast DDS XML profiles file, loaded over the built-in one [env TAUGAIT_DDS_PROFILES_FILE]")
      ->check(CLI::ExistingFile);
  app.add_option_function<std::string>(
         "--security-dir", [&o](const std::string& d) { o.dds.security_dir = d; },
         "DDS Security: certificates, keys, governance and permissions made by scripts/make_certs.sh "
         "[env TAUGAIT_SECURITY_DIR]")
      ->check(CLI::ExistingDirectory);
  app.add_flag("--require-security", o.dds.require_security,
               "Refuse to start without DDS Security (no --security-dir) [env TAUGAIT_REQUIRE_SECURITY=1]");
  app.add_option("--security-role", o.dds.security_role,
                 "DDS Security identity to use: evolution, worker, controller, sim, bridge or monitor [default: the "
                 "command's own; env TAUGAIT_SECURITY_ROLE]");
  app.add_flag("--dds-type-information", o.dds.type_information,
               "Announce XTypes TypeInformation with every endpoint (Fast DDS peers only: Cyclone DDS 0.10 then "
               "ignores every taugait endpoint) [env TAUGAIT_DDS_TYPE_INFORMATION=1]");
  app.add_option("--domain", o.dds.domain, "DDS domain id [env TAUGAIT_DOMAIN]")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--robot", o.robot,
                 "The robot: the config set's robots/NAME/ (URDF, servo table, substrate, legs), for this command "
                 "and every process it starts [default: quadratot; env TAUGAIT_ROBOT]");
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error, critical or off [env TAUGAIT_LOG_LEVEL]")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
}

}  // namespace taugait::cli
