// `taugait security check DIR`: what a DDS Security directory allows, and what is wrong with it.
#include <iostream>

#include <taugait/cli/security_cli.hpp>
#include <taugait/dds/security_check.hpp>

namespace taugait::cli {

namespace {
std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& t : v) s += (s.empty() ? "" : " ") + t;
  return s.empty() ? "nothing" : s;
}
}  // namespace

void add_security_commands(CLI::App& app, int& status) {
  auto* sec = app.add_subcommand("security", "DDS Security material: check a directory made by scripts/make_certs.sh");
  sec->require_subcommand(1);
  auto dir = std::make_shared<std::string>();
  auto* check = sec->add_subcommand(
      "check",
      "Validate a security directory (CA chain, expiry, key match, signatures) and print what each identity may do");
  check->add_option("dir", *dir, "The directory (e.g. security/sim)")->required();
  check->callback([dir, &status] {
    const dds::SecurityReport r = dds::check_security_dir(*dir);
    std::cout << *dir << ":\n";
    if (r.ca_key_present)
      std::cout << "  problem: holds ca.key.pem, the CA's private key: participants refuse this directory (keep the CA "
                   "offline, give hosts DIR/<role>)\n";
    for (const auto& p : r.problems) std::cout << "  problem: " << p << "\n";
    for (const auto& id : r.identities) {
      std::cout << "  " << id.role << ": " << id.subject << ", valid until " << id.valid_until << "\n"
                << "    publishes " << joined(id.publish) << "\n    subscribes " << joined(id.subscribe) << "\n";
      for (const auto& p : id.problems) std::cout << "    problem: " << p << "\n";
    }
    std::cout << (r.ok() ? "ok\n" : "not usable as it is\n");
    status = r.ok() ? 0 : 1;
  });
}

}  // namespace taugait::cli
