#include <taugait/evolution/random.hpp>

#include <sstream>
#include <stdexcept>

namespace taugait::evolution {

std::string rng_state(const Rng& rng) {
  std::ostringstream s;
  s << rng;
  return s.str();
}

void set_rng_state(Rng& rng, const std::string& state) {
  std::istringstream s(state);
  Rng r;
  s >> r;
  if (s.fail()) throw std::invalid_argument("random engine state is malformed");
  std::string rest;
  if (s >> rest) throw std::invalid_argument("random engine state has trailing data");
  rng = r;
}

}  // namespace taugait::evolution
