#include <taugait/experiment/transfer_study.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/robot/robot.hpp>

namespace taugait::experiment {

namespace fs = std::filesystem;

TransferOutcome run_transfer(const StudyPlan& plan, const fs::path& dir, TransferRig& rig, const TransferSettings& s,
                             const std::function<bool()>& stop, std::ostream& progress) {
  TransferOutcome out;
  bool any_champion = false;
  for (const StudyRun& run : study_runs(plan, dir)) {
    if (!s.runs.empty() && std::find(s.runs.begin(), s.runs.end(), run.id()) == s.runs.end()) continue;
    if (!fs::exists(run.dir / "champion.genome.yaml")) continue;
    any_champion = true;
    if (stop && stop()) {
      out.interrupted = true;
      return out;
    }
    progress << "transfer: " << run.id() << " in the simulator" << std::flush;
    const TransferReplay sim = rig.in_simulator(run);
    progress << ", through the bridge" << std::flush;
    const TransferReplay servo = rig.through_bridge(run);
    TransferRow r{run.id(),
                  sim.score.fitness,
                  sim.score.fitness_distance,
                  sim.score.fitness_frequency,
                  servo.score.fitness_frequency,
                  compare_signals(sim.signals, servo.signals, 0.0)};
    progress << fmt::format(": F_m {:.2f} / {:.2f}, joints differ by {:.3f} rad RMS\n", r.sim_fm, r.servo_fm,
                            r.comparison.position_rms);
    out.rows.push_back(r);
  }
  if (!any_champion) throw BadInput("'" + dir.string() + "' has no champion.genome.yaml in its runs");
  return out;
}

namespace {

std::string transfer_csv(const std::vector<TransferRow>& rows) {
  std::ostringstream csv;
  csv << "run,sim_F,sim_F_d,sim_F_m,servo_F_m,ticks,position_rms,command_rms,sim_tracking_rms,servo_tracking_rms";
  if (!rows.empty())
    for (const auto& n : rows.front().comparison.joint_names) csv << ",position_rms_" << n;
  csv << "\n";
  for (const TransferRow& r : rows) {
    const TransferComparison& c = r.comparison;
    csv << fmt::format("{},{},{},{},{},{},{},{},{},{}", r.run, r.sim_f, r.sim_fd, r.sim_fm, r.servo_fm, c.ticks,
                       c.position_rms, c.command_rms, c.sim_tracking_rms, c.servo_tracking_rms);
    for (double v : c.position_rms_joint) csv << fmt::format(",{}", v);
    csv << "\n";
  }
  return csv.str();
}

std::string transfer_md(const std::string& study_name, const std::vector<TransferRow>& rows,
                        const TransferSettings& s) {
  std::ostringstream md;
  md << "# Sim-to-real check: " << study_name << "\n\n"
     << "Each champion replayed in the simulator (lock-step) and in real time through controller -> `taugait bridge` "
        "-> nine emulated AX-12A (`"
     << fmt::format("{}", s.latency_ms)
     << " ms` emulated USB adapter latency), after the bridge's start-up ramp. The emulated servos have no load, no "
        "ground and no odometry: distance (F_d) is not comparable; F_m (motor frequency, from measured joints), the "
        "joint trajectories and the tracking errors are. All errors are RMS over ticks and joints, in rad.\n\n"
     << "| run | sim F | sim F_d | sim F_m | servo F_m | joints sim vs servo | commands sim vs servo | tracking sim | "
        "tracking servo |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const TransferRow& r : rows) {
    const TransferComparison& c = r.comparison;
    md << fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n", r.run,
                      r.sim_f, r.sim_fd, r.sim_fm, r.servo_fm, c.position_rms, c.command_rms, c.sim_tracking_rms,
                      c.servo_tracking_rms);
  }
  md << "\nCommand: `taugait experiment transfer " << s.study_argument << " --latency-ms " << s.latency_ms
     << "`. Commands that differ by 0 mean the controller ignores its feedback (an open-loop gait); otherwise they "
        "differ where the measured joints do. The emulated servos move at their speed limit (59 rpm) without load, so "
        "the servo side's tracking error is a lower bound for a real robot, whose load the simulator models.\n";
  return md.str();
}

}  // namespace

void write_transfer_files(const fs::path& out, const std::string& study_name, const std::vector<TransferRow>& rows,
                          const TransferSettings& s) {
  fs::create_directories(out);
  evolution::write_file_atomically(out / "transfer.csv", transfer_csv(rows));
  evolution::write_file_atomically(out / "transfer.md", transfer_md(study_name, rows, s));
}

}  // namespace taugait::experiment
