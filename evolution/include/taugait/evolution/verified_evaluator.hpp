// A batch evaluator that does not take remote results on trust: after the inner evaluator (DDS
// workers, say) has scored a batch, the best outcome is scored again by a local evaluator, and
// while the two disagree the local outcome replaces it and the next best is checked. So the
// genome that evolution ranks first, and records as champion, always has a fitness this process
// computed itself: a forged or miscomputed result (a worker with other configs) can never become
// the champion, at the cost of about one extra trial per batch. A best outcome that is a failure
// is left alone (then every outcome failed, which the caller must see as such).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

#include <taugait/evolution/batch_evaluator.hpp>

namespace taugait::evolution {

class BestVerifiedEvaluator : public BatchEvaluator {
 public:
  // Called for each contradicted outcome, before it is replaced by `local`.
  using OnMismatch = std::function<void(std::size_t index, const Outcome& remote, const Outcome& local)>;

  BestVerifiedEvaluator(BatchEvaluator& inner, GenomeEvaluator local, OnMismatch on_mismatch = {});
  std::vector<Outcome> evaluate(std::span<const Genome> batch) override;

  std::size_t rescored() const { return rescored_; }          // local trials run
  std::size_t contradicted() const { return contradicted_; }  // outcomes replaced

 private:
  BatchEvaluator& inner_;
  GenomeEvaluator local_;
  OnMismatch on_mismatch_;
  std::size_t rescored_ = 0, contradicted_ = 0;
};

// Whether two outcomes of one genome agree: both failed, or both ran with the same fitness
// (to 1e-9: a trial is deterministic, so an honest re-score is the same number).
bool same_outcome(const Outcome& a, const Outcome& b);

}  // namespace taugait::evolution
