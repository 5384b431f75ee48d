// A gait trial's score, typed: F (what evolution maximises) and its named parts, after
// SharpNEAT's FitnessInfo (a primary fitness and auxiliary scores). One table, score_parts(),
// names and orders the parts for every place a score is written or read: the evolution core's
// Outcome, the wire's EvaluationResult, a champion file's info, the result file of `taugait run`.
// A part a reader expects and does not find is an error that names it, never a zero.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/sim/trial.hpp>

namespace taugait::gait {

// Legs a score may carry: one phi_i per leg the trial scores (trial.yaml: legs), at most one per
// joint (the wire's msg::LEG_MAX). The Quadratot's trial scores five: four legs and the midline
// joint as a one-joint leg; the hexapod's six.
inline constexpr std::size_t kMaxLegs = 32;

struct Score {
  double fitness = 0;                 // F = min(F_d, F_m), or 0 after a fall with fall_policy fail
  double fitness_distance = 0;        // F_d
  double fitness_frequency = 0;       // F_m
  double distance = 0;                // m, planar, trial start to end
  std::vector<double> leg_frequency;  // phi_i, Hz, one per scored leg (at most kMaxLegs)
  bool fell = false;
  friend bool operator==(const Score&, const Score&) = default;
};

// One named part of a score after F, other than the legs' phi_i; a flag part (fell) is 1 or 0
// where a number is needed.
struct ScorePart {
  std::string_view name;
  double (*get)(const Score&);
  void (*set)(Score&, double);
  bool flag = false;
  bool in_champion_file = true;  // champion files have never carried `fell`; the committed ones must read
};

// The named parts after F: fitness_distance, fitness_frequency, distance, fell. In an outcome's
// metrics and a champion file the legs' phi_0..phi_{n-1} come between distance and fell.
std::span<const ScorePart> score_parts();
// "phi_<leg>": a leg's part in a champion file.
std::string leg_part_name(std::size_t leg);

// The trial's score. BadInput when it scores more than kMaxLegs legs (trial.yaml: legs): never
// truncated silently.
Score score_of(const sim::TrialResult& r);

// The outcome the evolution core sees: fitness F, metrics F_d, F_m, distance, phi_0..phi_{n-1},
// fell (1 or 0).
evolution::Outcome to_outcome(const Score& s);
// Why `o` is not a gait score's outcome (fewer metrics than the named parts, or more legs than
// kMaxLegs); "" when it is one or carries an error.
std::string outcome_shape_problem(const evolution::Outcome& o);
// Back from an outcome. An outcome with an error scores nothing (every part 0, no legs); one of
// another shape is BadInput (it came from another evaluator).
Score score_of(const evolution::Outcome& o);

// A champion file's info: F, every part with in_champion_file, phi_0..phi_{n-1}, and the
// generation it was evaluated in (the keys the committed champion files have).
std::map<std::string, double> champion_info(const Score& s, std::uint32_t generation);
struct ChampionInfo {
  Score score;
  std::uint32_t generation = 0;
};
// What a champion file says of its genome; BadInput naming `file` and the missing key. Its legs
// are its phi_0, phi_1, ... up to the first missing one; a phi_k after a gap is BadInput.
ChampionInfo read_champion_info(const evolution::GenomeFile& champion, const std::filesystem::path& file);

// `taugait run --result`'s JSON: the score's keys (legs as one array "leg_frequency", fell as a
// boolean) and the fall time; doubles written exactly.
std::string result_json(const Score& s, double fall_time);
// Reads such a file back; BadInput naming the file and the missing or malformed key.
Score read_result_file(const std::filesystem::path& file);

}  // namespace taugait::gait
