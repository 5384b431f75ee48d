#include <taugait/controller/controller_core.hpp>

namespace taugait::controller {

ControllerCore::ControllerCore(gait::GaitSetup setup) : setup_(std::move(setup)), actuation_(setup_.sim.trial) {}

void ControllerCore::offer(const evolution::Genome& genome, evolution::Method method) {
  gait::GaitSetup s = setup_;
  s.method = method;
  auto next = std::make_unique<gait::GaitController>(gait::make_controller(genome, s));  // may throw
  std::lock_guard lock(mutex_);
  staged_ = std::move(next);
  staged_id_ = genome.id;
}

bool ControllerCore::has_genome() {
  std::lock_guard lock(mutex_);
  return running_ || staged_;
}

robot::JointArray ControllerCore::step() {
  {
    std::lock_guard lock(mutex_);
    if (staged_) {  // the tick boundary: swap whole controllers, never inside step()
      running_ = std::move(staged_);
      genome_id_ = staged_id_;
    }
  }
  const std::size_t joints = setup_.sim.model.joint_count();
  return running_ ? gait::seam_targets(running_->step(), joints) : robot::JointArray(joints);
}

robot::JointTargets ControllerCore::tick() {
  robot::JointTargets t;
  t.seq = ++seq_;
  const robot::JointArray out = step();
  t.position = running_ ? actuation_.push(out) : out;
  return t;
}

}  // namespace taugait::controller
