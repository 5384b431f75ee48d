#include <taugait/evolution/verified_evaluator.hpp>

#include <cmath>
#include <vector>

namespace taugait::evolution {

bool same_outcome(const Outcome& a, const Outcome& b) {
  if (a.error.empty() != b.error.empty()) return false;
  return !a.error.empty() || std::fabs(a.fitness - b.fitness) <= 1e-9;
}

BestVerifiedEvaluator::BestVerifiedEvaluator(BatchEvaluator& inner, GenomeEvaluator local, OnMismatch on_mismatch)
    : inner_(inner), local_(std::move(local)), on_mismatch_(std::move(on_mismatch)) {}

std::vector<Outcome> BestVerifiedEvaluator::evaluate(std::span<const Genome> batch) {
  std::vector<Outcome> out = inner_.evaluate(batch);
  std::vector<bool> verified(out.size(), false);
  // Each pass verifies one outcome, so this ends after at most batch.size() local trials.
  while (true) {
    std::size_t best = out.size();
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (best == out.size() || out[i].fitness > out[best].fitness) best = i;  // first of ties, as evolution picks
    }
    // A failed trial (fitness 0) ranks nowhere: an all-failed batch stays as it is, for the caller.
    if (best == out.size() || verified[best] || !out[best].error.empty()) break;
    verified[best] = true;
    Outcome local;
    try {
      local = local_(batch[best]);
    } catch (const std::exception& e) {
      local = Outcome{0, {}, e.what()};
    }
    ++rescored_;
    if (same_outcome(out[best], local)) continue;
    ++contradicted_;
    if (on_mismatch_) on_mismatch_(best, out[best], local);
    out[best] = std::move(local);
  }
  return out;
}

}  // namespace taugait::evolution
