// Whether a study may be continued: one study is one set-up and one program, so a resume is
// refused when its configs, its NEAT parameters or (unless asked for) the binary differ from what
// began it. The CLI passes this binary's commit; tests pass any.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>

namespace taugait::experiment {

// "fnv1a64:<16 hex digits>" of a NEAT parameters file's bytes. With `like` of the older form
// (16 hex digits alone, the legacy FNV basis), the hash in that form. BadInput for an unreadable
// file.
std::string neat_config_hash(const std::string& path, const std::string& like = "");

// Checks `plan` (the study.yaml of `study_dir`) against the configs as they are now and against
// `commit`, the binary's. BadInput naming what changed: the configs (by file), the NEAT
// parameters, or the commit when `allow_other_binary` is false. Returns the warnings a resume
// goes on with (a fingerprint of a form that cannot be compared; another binary, as allowed).
std::vector<std::string> check_resumable(const std::filesystem::path& study_dir, const StudyPlan& plan,
                                         const std::string& commit, bool allow_other_binary);

}  // namespace taugait::experiment
