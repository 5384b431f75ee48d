// What a trial's outcome depends on besides the genome, as text that travels with every
// evaluation request: per config file, 8 hex digits of a hash of its content. YAML and URDF files
// count as parsed (sorted keys and attributes, numbers by value, no comments or layout), so a
// reformatted file, a comment or 0.50 for 0.5 matches; the trial's duration and control_rate are
// left out because requests carry them. A worker whose
// fingerprint differs from a request's would score another problem, so it refuses, naming the
// files that differ. (The binary is not in it: one build per deployment is assumed.)
#pragma once

#include <string>

namespace taugait::gait {

// "fp3 robot/quadratot.urdf=1a2b3c4d robot/ax12a.yaml=… sim/bullet.yaml=… sim/trial.yaml=…
// substrate/quadratot.yaml=…" for the configs in `config_dir` ("" = the default): per file, the
// low 32 bits of the standard FNV-1a of its canonical content. At most 256 characters.
// BadInput when a file cannot be read or parsed. The first word names the form: "fp2" is the
// same with the legacy FNV basis (config/fnv1a.hpp); older fingerprints (hashes of YAML with
// numbers as text and of the URDF's bytes) have no such word.
// `like`: a fingerprint of either form to compare with (a run begun by an earlier build); the
// result is then made in its form. Empty: the current form.
inline constexpr const char* kFormat = "fp3";
std::string setup_fingerprint(const std::string& config_dir = "", const std::string& like = "");
// Whether `fingerprint` is of a form that can be made now (fp2, fp3), so that it can be compared.
bool comparable_form(const std::string& fingerprint);

// "" when the two agree; else the files whose parts differ ("sim/trial.yaml, sim/bullet.yaml"),
// or "the fingerprint's form" when they do not even name the same files.
std::string fingerprint_difference(const std::string& mine, const std::string& theirs);

}  // namespace taugait::gait
