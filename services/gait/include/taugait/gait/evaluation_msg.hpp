// The one conversion between a trial's score and the wire's msg::EvaluationResult, both ways,
// so that the score's layout (gait::Metric) is written down once.
#pragma once

#include <string>

#include <taugait/msg/evaluation.h>
#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::gait {

// The result `worker` sends for `request`, before its score: the run, generation, request and
// genome it answers, and who answers (what the service checks a result against).
msg::EvaluationResult reply_to(const msg::EvaluationRequest& request, const std::string& worker);

// Fills the score fields of `r` (F, F_d, F_m, distance, phi_i, fell) from `t`. InvalidInput when
// the trial scores more legs than the wire carries (msg::LEG_COUNT): never truncated silently.
void put_score(msg::EvaluationResult& r, const sim::TrialResult& t);

// The score a result carries, as the evolution core sees it: the same Outcome gait::to_outcome
// gives for the trial itself. A result with an error has F = 0 and the error.
evolution::Outcome outcome_of(const msg::EvaluationResult& r);

}  // namespace taugait::gait
