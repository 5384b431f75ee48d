// The one conversion between a gait Score and the wire's messages (msg::EvaluationResult,
// msg::Champion), so that the wire's fields are read and written in one place.
#pragma once

#include <string>

#include <taugait/msg/evaluation.h>
#include <taugait/msg/run.h>
#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/gait/score.hpp>

namespace taugait::gait {

// The result `worker` sends for `request`, before its score: the run, generation, request and
// genome it answers, and who answers (what the service checks a result against).
msg::EvaluationResult reply_to(const msg::EvaluationRequest& request, const std::string& worker);

// Fills the score fields of `r` (F, F_d, F_m, distance, phi_i, fell).
void put_score(msg::EvaluationResult& r, const Score& s);
Score score_of(const msg::EvaluationResult& r);

// The score a result carries, as the evolution core sees it: the same Outcome to_outcome gives
// for the trial itself. A result with an error has F = 0 and the error.
evolution::Outcome outcome_of(const msg::EvaluationResult& r);

// Fills a champion message's score fields (F, F_d, F_m, distance).
void put_score(msg::Champion& c, const Score& s);

}  // namespace taugait::gait
