#include <taugait/dds/options.hpp>

#include <charconv>
#include <cstdlib>
#include <string_view>

namespace taugait::dds {

namespace {

// A yes/no environment variable: unset or empty keeps `fallback`; anything but 1, 0, true or
// false is an error that names the variable.
bool boolean_variable(const char* name, bool fallback) {
  const char* r = std::getenv(name);
  if (!r || !*r) return fallback;
  const std::string_view v(r);
  if (v != "1" && v != "0" && v != "true" && v != "false")
    throw DdsError(std::string(name) + "='" + std::string(v) + "' is not 1, 0, true or false");
  return v == "1" || v == "true";
}

}  // namespace

DdsOptions options_from_environment() {
  DdsOptions o;
  if (const char* p = std::getenv("TAUGAIT_DDS_PROFILE"); p && *p) o.profile = p;
  if (const char* f = std::getenv("TAUGAIT_DDS_PROFILES_FILE"); f && *f) o.profiles_file = f;
  if (const char* d = std::getenv("TAUGAIT_DOMAIN"); d && *d) {
    std::string_view s(d);
    std::uint32_t v = 0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || v > 232) {
      throw DdsError("TAUGAIT_DOMAIN='" + std::string(s) + "' is not a DDS domain id (0..232)");
    }
    o.domain = v;
  }
  // Set but empty is a deployment typo, not a request for no security: fail closed.
  if (const char* d = std::getenv("TAUGAIT_SECURITY_DIR")) {
    if (!*d)
      throw DdsError(
          "TAUGAIT_SECURITY_DIR is set but empty: give the directory scripts/make_certs.sh made for this "
          "host, or unset it to run without DDS Security");
    o.security_dir = d;
  }
  o.require_security = boolean_variable("TAUGAIT_REQUIRE_SECURITY", o.require_security);
  if (const char* r = std::getenv("TAUGAIT_SECURITY_ROLE"); r && *r) o.security_role = r;
  o.type_information = boolean_variable("TAUGAIT_DDS_TYPE_INFORMATION", o.type_information);
  return o;
}

DdsOptions for_component(DdsOptions options, std::string participant_name, const std::string& role) {
  options.participant_name = std::move(participant_name);
  if (options.security_role.empty()) options.security_role = role;
  return options;
}

std::vector<std::string> command_line_arguments(const DdsOptions& dds) {
  std::vector<std::string> args{"--dds-profile", dds.profile, "--domain", std::to_string(dds.domain)};
  if (dds.profiles_file) args.insert(args.end(), {"--dds-profiles", dds.profiles_file->string()});
  if (dds.type_information) args.push_back("--dds-type-information");
  if (dds.security_dir) args.insert(args.end(), {"--security-dir", dds.security_dir->string()});
  return args;
}

}  // namespace taugait::dds
