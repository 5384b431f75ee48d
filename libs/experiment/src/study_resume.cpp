#include <taugait/experiment/study_resume.hpp>

#include <fmt/format.h>

#include <taugait/config/fnv1a.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/neat_config.hpp>
#include <taugait/gait/setup_fingerprint.hpp>

namespace taugait::experiment {

std::string neat_config_hash(const std::string& path, const std::string& like) {
  if (like.empty() || like.starts_with(kNeatValuesHash))
    return fmt::format("{}{:016x}", kNeatValuesHash,
                       config::fnv1a64(evolution::neat_config_yaml(evolution::load_neat_config(path))));
  const std::string text = config::read_input_file_or_throw<BadInput>(path, config::kMaxConfigBytes, "NEAT config");
  const bool legacy = like.find(':') == std::string::npos;
  if (legacy) return fmt::format("{:016x}", config::fnv1a64(text, config::kLegacyBasis));
  return fmt::format("fnv1a64:{:016x}", config::fnv1a64(text));
}

std::vector<std::string> check_resumable(const std::filesystem::path& dir, const StudyPlan& plan,
                                         const std::string& commit, bool allow_other_binary) {
  std::vector<std::string> warnings;
  // One study, one set-up: runs evolved under other configs must not join it.
  if (!plan.setup_fingerprint.empty() && !gait::comparable_form(plan.setup_fingerprint)) {
    warnings.push_back(dir.string() +
                       "'s set-up fingerprint is of an older form and cannot be compared: its configs are not checked");
  } else if (!plan.setup_fingerprint.empty()) {
    const std::string now = gait::setup_fingerprint(plan.config_dir, plan.setup_fingerprint);
    if (const std::string diff = gait::fingerprint_difference(now, plan.setup_fingerprint); !diff.empty())
      throw BadInput("'" + dir.string() + "' was begun with other configs (" + diff +
                     " changed since): its runs and new ones would not be comparable; start a new study");
  }
  if (!plan.neat_config_hash.empty() &&
      neat_config_hash(plan.neat_config, plan.neat_config_hash) != plan.neat_config_hash)
    throw BadInput("'" + dir.string() + "' was begun with other NEAT parameters (" + plan.neat_config +
                   " changed since); start a new study");
  // One study, one binary: runs of another build are not from one program (the simulator, the
  // fitness or the decoder may differ), unless asked for, and then each run's run.yaml says so.
  if (!plan.source_commit.empty() && commit != plan.source_commit) {
    if (!allow_other_binary)
      throw BadInput(fmt::format(
          "'{}' was begun by commit {}; this binary is from {}: its runs and the ones this binary would add or "
          "continue are not from one program. Resume with that binary, or pass --allow-other-binary (each "
          "run's run.yaml then records which sessions were computed by which binary)",
          dir.string(), plan.source_commit, commit));
    warnings.push_back(fmt::format("{} was begun by commit {}; this binary is from {}: resuming anyway, as asked",
                                   dir.string(), plan.source_commit, commit));
  }
  return warnings;
}

}  // namespace taugait::experiment
