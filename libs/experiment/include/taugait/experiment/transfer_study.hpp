// The sim-to-real check over a study, as a core: which champions are replayed, in what order, what
// is compared and what is written. How a champion is replayed (child processes, a bridge, an
// emulated bus) is the TransferRig seam, so tests drive the core with a fake rig and the CLI
// supplies the real one.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <taugait/experiment/study.hpp>
#include <taugait/experiment/transfer.hpp>
#include <taugait/gait/score.hpp>

namespace taugait::experiment {

// One replay of a champion: its score and the joint signals it recorded.
struct TransferReplay {
  gait::Score score;
  JointSignals signals;
};

class TransferRig {
 public:
  virtual ~TransferRig() = default;
  // The champion in the simulator, lock-step.
  virtual TransferReplay in_simulator(const StudyRun& run) = 0;
  // The same champion in real time through controller -> bridge -> servos.
  virtual TransferReplay through_bridge(const StudyRun& run) = 0;
};

struct TransferRow {
  std::string run;
  double sim_f = 0, sim_fd = 0, sim_fm = 0, servo_fm = 0;
  TransferComparison comparison;
};

struct TransferSettings {
  std::vector<std::string> runs;  // run ids to check; empty: every run with a champion
  double latency_ms = 1;          // the emulated USB adapter's, for the report
  std::string study_argument;     // the study directory as the user named it, for the command line
};

struct TransferOutcome {
  std::vector<TransferRow> rows;
  bool interrupted = false;  // `stop` said so before every run was checked; rows has those done
};

// Each run of the study (study_runs order) that has a champion and is selected, replayed by `rig`
// in the simulator and then through the bridge, and compared tick by tick from t = 0. `stop` is
// asked before each run. A line per run goes to `progress`. BadInput when no run has a champion.
TransferOutcome run_transfer(const StudyPlan& plan, const std::filesystem::path& study_dir, TransferRig& rig,
                             const TransferSettings& settings, const std::function<bool()>& stop,
                             std::ostream& progress);

// transfer.csv (exact values, one row per run, per-joint columns) and transfer.md (the table for
// people) under `out`, each written atomically.
void write_transfer_files(const std::filesystem::path& out, const std::string& study_name,
                          const std::vector<TransferRow>& rows, const TransferSettings& settings);

}  // namespace taugait::experiment
