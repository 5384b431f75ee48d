// The substrate controller, independent of where its robot is: it holds the gait controller a
// genome decodes into and produces one set of joint targets per tick. A new genome can be offered
// from any thread at any time; it is decoded there and takes effect at the next tick boundary,
// never within a tick.
#pragma once

#include <memory>
#include <mutex>
#include <optional>

#include <taugait/gait/gait.hpp>
#include <taugait/gait/gait_controller.hpp>
#include <taugait/robot/robot.hpp>
#include <taugait/sim/actuation.hpp>

namespace taugait::controller {

class ControllerCore {
 public:
  explicit ControllerCore(gait::GaitSetup setup);
  // Decodes and stages `genome` (BadInput if malformed; the running genome stays).
  void offer(const evolution::Genome& genome, evolution::Method method);
  bool has_genome();
  // The next tick's targets (the staged genome, if any, starts here from its first tick).
  // Without any genome: the zero pose.
  robot::JointTargets tick();
  // The same tick without the actuation and the seq: the controller's own output, for a trial
  // loop that applies the trial's actuation itself (sim::run_trial).
  robot::JointArray step();
  std::uint64_t genome_id() const { return genome_id_; }
  std::uint64_t ticks() const { return seq_; }
  const gait::GaitSetup& setup() const { return setup_; }

 private:
  gait::GaitSetup setup_;
  std::mutex mutex_;
  std::unique_ptr<gait::GaitController> staged_;
  std::uint64_t staged_id_ = 0;
  std::unique_ptr<gait::GaitController> running_;
  std::uint64_t genome_id_ = 0;
  std::uint64_t seq_ = 0;
  sim::Actuation actuation_;  // the trial's command averaging and latency
};

}  // namespace taugait::controller
