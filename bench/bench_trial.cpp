// In-process trial of a genome file, timed (the baseline of lockstep_trial.sh).
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <taugait/evolution/serialization.hpp>
#include <taugait/gait/gait.hpp>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const auto file = taugait::evolution::load_genome(argv[1]);
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  const auto setup = taugait::gait::load_gait_setup(taugait::evolution::method_from_name(file.method));
  const auto t0 = std::chrono::steady_clock::now();
  double f = 0;
  for (int i = 0; i < runs; ++i) f = taugait::gait::run_gait_trial(file.genome, setup).fitness;
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / runs;
  std::printf("in-process trial: %.1f ms per trial (fitness %.4f)\n", ms, f);
  return 0;
}
