// Whether a study may be continued: one study is one set-up and one program, so a resume is
// refused when its configs, its NEAT parameters or (unless asked for) the binary differ from what
// began it. The CLI passes this binary's commit; tests pass any.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <taugait/experiment/study.hpp>

namespace taugait::experiment {

// The NEAT parameters' hash a study records: "neat-values:fnv1a64:<16 hex digits>", FNV-1a 64 of
// the parameters as this binary reads them (evolution::neat_config_yaml of the parsed file), so a
// comment, the keys' order or another spelling of a value (0.50 for 0.5) is no change, and a
// default that changed is. With `like` of an older form, the hash in that form: "fnv1a64:<16 hex>"
// of the file's bytes, or 16 hex digits alone (the legacy FNV basis). BadInput for an unreadable
// or invalid file.
inline constexpr std::string_view kNeatValuesHash = "neat-values:fnv1a64:";
std::string neat_config_hash(const std::string& path, const std::string& like = "");

// Checks `plan` (the study.yaml of `study_dir`) against the configs as they are now and against
// `commit`, the binary's. BadInput naming what changed: the configs (by file), the NEAT
// parameters, or the commit when `allow_other_binary` is false. Returns the warnings a resume
// goes on with (a fingerprint of a form that cannot be compared; another binary, as allowed).
std::vector<std::string> check_resumable(const std::filesystem::path& study_dir, const StudyPlan& plan,
                                         const std::string& commit, bool allow_other_binary);

}  // namespace taugait::experiment
