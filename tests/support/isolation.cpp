#include "isolation.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

namespace taugait::test {

std::vector<std::string> network_interfaces() {
  // /proc/self/net is per network namespace; /sys/class/net shows the namespace sysfs was
  // mounted in, which is the host's inside `unshare --net`.
  std::vector<std::string> names;
  std::ifstream dev("/proc/self/net/dev");
  std::string line;
  for (int n = 0; std::getline(dev, line); ++n) {
    if (n < 2) continue;  // two header lines
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string name = line.substr(0, colon);
    name.erase(0, name.find_first_not_of(' '));
    names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string isolation_problem() {
  const char* flag = std::getenv("TAUGAIT_ISOLATED");
  if (!flag || std::string(flag) != "1") {
    return "TAUGAIT_ISOLATED is not 1: run the suite through scripts/test.sh (or scripts/isolated)";
  }
  const auto names = network_interfaces();
  // The multi-host harness (tests/multihost/with_hosts.sh) adds its bridge and veth ends, all
  // named tg-*, inside the private namespace; nothing else may be there.
  const char* multihost = std::getenv("TAUGAIT_MULTIHOST");
  const bool harness = multihost && std::string(multihost) == "1";
  for (const auto& n : names) {
    if (n == "lo" || (harness && n.rfind("tg-", 0) == 0)) continue;
    return "network interface '" + n + "' is visible: this is not a private network namespace";
  }
  return {};
}

}  // namespace taugait::test
