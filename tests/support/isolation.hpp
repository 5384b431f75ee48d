// Tests that open DDS participants must run inside a private network namespace (loopback only),
// so that discovery multicast never leaves the machine.
#pragma once

#include <string>
#include <vector>

namespace taugait::test {

// Network interfaces of the current network namespace (from /proc/self/net/dev).
std::vector<std::string> network_interfaces();

// Empty when isolated (TAUGAIT_ISOLATED=1 and no interface but lo); otherwise why not.
std::string isolation_problem();

}  // namespace taugait::test
