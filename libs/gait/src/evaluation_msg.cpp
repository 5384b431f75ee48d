#include <taugait/gait/evaluation_msg.hpp>

#include <string>
#include <utility>

#include <taugait/errors/errors.hpp>

namespace taugait::gait {

static_assert(msg::LEG_MAX == kMaxLegs, "the wire's legs and the score's legs have one bound");

msg::EvaluationResult reply_to(const msg::EvaluationRequest& request, const std::string& worker) {
  msg::EvaluationResult r;
  r.run_id(request.run_id());
  r.generation(request.generation());
  r.request_id(request.request_id());
  r.genome_id(request.genome().id());
  r.worker_id(worker);
  return r;
}

void put_score(msg::EvaluationResult& r, const Score& s) {
  r.fitness(s.fitness);
  r.fitness_distance(s.fitness_distance);
  r.fitness_frequency(s.fitness_frequency);
  r.distance(s.distance);
  r.leg_frequency() = s.leg_frequency;
  r.fell(s.fell);
}

Score score_of(const msg::EvaluationResult& r) {
  Score s;
  s.fitness = r.fitness();
  s.fitness_distance = r.fitness_distance();
  s.fitness_frequency = r.fitness_frequency();
  s.distance = r.distance();
  s.leg_frequency = r.leg_frequency();
  s.fell = r.fell();
  return s;
}

evolution::Outcome outcome_of(const msg::EvaluationResult& r) {
  evolution::Outcome o = to_outcome(score_of(r));
  o.error = r.error().to_string();
  if (!o.error.empty()) o.fitness = 0;
  return o;
}

void put_score(msg::Champion& c, const Score& s) {
  c.fitness(s.fitness);
  c.fitness_distance(s.fitness_distance);
  c.fitness_frequency(s.fitness_frequency);
  c.distance(s.distance);
}

}  // namespace taugait::gait
