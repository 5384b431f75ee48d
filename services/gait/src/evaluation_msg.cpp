#include <taugait/gait/evaluation_msg.hpp>

#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <taugait/evolution/errors.hpp>
#include <taugait/gait/gait.hpp>

namespace taugait::gait {

static_assert(msg::LEG_COUNT == kLegMetrics, "the wire's legs and the score's legs are the same list");
static_assert(
    std::tuple_size_v<std::remove_reference_t<decltype(std::declval<msg::EvaluationResult&>().leg_frequency())>> ==
        msg::LEG_COUNT,
    "idl/evaluation.idl: leg_frequency has LEG_COUNT elements");

msg::EvaluationResult reply_to(const msg::EvaluationRequest& request, const std::string& worker) {
  msg::EvaluationResult r;
  r.run_id(request.run_id());
  r.generation(request.generation());
  r.request_id(request.request_id());
  r.genome_id(request.genome().id());
  r.worker_id(worker);
  return r;
}

void put_score(msg::EvaluationResult& r, const sim::TrialResult& t) {
  if (t.leg_frequency.size() > msg::LEG_COUNT)
    throw evolution::InvalidInput("the trial scores " + std::to_string(t.leg_frequency.size()) +
                                  " legs; an evaluation result carries " + std::to_string(msg::LEG_COUNT) +
                                  " (trial.yaml: legs)");
  r.fitness(t.fitness);
  r.fitness_distance(t.fitness_distance);
  r.fitness_frequency(t.fitness_frequency);
  r.distance(t.distance);
  r.leg_frequency().fill(0.0);
  for (std::size_t i = 0; i < t.leg_frequency.size(); ++i) r.leg_frequency()[i] = t.leg_frequency[i];
  r.fell(t.fell);
}

evolution::Outcome outcome_of(const msg::EvaluationResult& r) {
  sim::TrialResult t;
  t.fitness = r.fitness();
  t.fitness_distance = r.fitness_distance();
  t.fitness_frequency = r.fitness_frequency();
  t.distance = r.distance();
  t.leg_frequency.assign(r.leg_frequency().begin(), r.leg_frequency().end());
  t.fell = r.fell();
  evolution::Outcome o = to_outcome(t);
  o.error = r.error().to_string();
  if (!o.error.empty()) o.fitness = 0;
  return o;
}

}  // namespace taugait::gait
