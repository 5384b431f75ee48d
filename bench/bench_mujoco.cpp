// A speed anchor: the same 6 s trial in taugait's Bullet simulator and in MuJoCo (Debian's
// libmujoco-dev), measured in one run, alternating, on one core. Both get the same robot (the
// URDF as urdfdom reads it, turned into MJCF here), the same rate (the default 480 Hz), the same
// AX-12A servo model applying its torque every physics step, the same open-loop pace and the
// same settled start. MuJoCo runs with its default solver (Newton, pyramidal cones). It is an
// anchor for speed only: friction combines differently (MuJoCo takes the larger coefficient, Bullet
// the product, so every MuJoCo geom gets the product) and the contact models differ, so the
// distances are printed as a sanity check, not compared.
//
//   bench_mujoco [TRIALS]     (default 20 of each, alternating; medians and their ratio)
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <taugait/sim/servo_model.hpp>
#include <taugait/sim/trial.hpp>

namespace sim = taugait::sim;
namespace robot = taugait::robot;

namespace {

// The pace of bench_sim: both sides half a period apart, knees a quarter period ahead.
robot::JointArray pace(long tick) {
  robot::JointArray q(robot::kQuadratotJoints);
  const double t = static_cast<double>(tick) / 160.0, w = 2 * std::numbers::pi * 1.32;
  const double phase[4] = {0, 0, std::numbers::pi, std::numbers::pi};
  for (int l = 0; l < 4; ++l) {
    q[2 * l] = 0.5 * std::sin(w * t + phase[l]);
    q[2 * l + 1] = 0.5 * std::sin(w * t + phase[l] + std::numbers::pi / 2);
  }
  return q;
}

std::string pose(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  std::ostringstream s;
  s.precision(17);
  s << "pos=\"" << t.translation().x() << ' ' << t.translation().y() << ' ' << t.translation().z() << "\" quat=\""
    << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << '"';
  return s.str();
}

// The robot model as MJCF: bodies nested as the URDF tree, one hinge per joint, the URDF
// inertias, collision shapes that touch only the ground (Bullet's self_collision is off).
std::string mjcf(const sim::SimSetup& s) {
  const sim::RobotModel& m = s.model;
  const sim::PhysicsParams& p = s.physics;
  const double dt = 1.0 / (s.trial.control_rate * p.substeps);
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"quadratot\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option timestep=\"" << dt << "\" gravity=\"0 0 " << -p.gravity << "\"/>\n<worldbody>\n"
    << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"2\" conaffinity=\"1\" friction=\"1 0 0\"/>\n";
  std::vector<std::vector<std::size_t>> children(m.links.size());
  for (std::size_t i = 1; i < m.links.size(); ++i) children[static_cast<std::size_t>(m.links[i].parent)].push_back(i);
  std::vector<bool> has_child(m.links.size());
  for (std::size_t i = 0; i < m.links.size(); ++i) has_child[i] = !children[i].empty();
  Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
  lift.translation().z() = p.spawn_clearance - m.lowest_point();
  auto emit = [&](auto&& self, std::size_t i) -> void {
    const sim::LinkSpec& l = m.links[i];
    const Eigen::Isometry3d local = l.parent < 0
                                        ? lift * l.zero_pose
                                        : m.links[static_cast<std::size_t>(l.parent)].zero_pose.inverse() * l.zero_pose;
    x << "<body name=\"" << l.name << "\" " << pose(local) << ">\n";
    if (l.parent < 0) {
      x << "<freejoint/>\n";
    } else {
      const sim::JointSpec& j = m.joints[static_cast<std::size_t>(l.joint)];
      x << "<joint name=\"" << j.name << "\" type=\"hinge\" axis=\"" << j.axis.x() << ' ' << j.axis.y() << ' '
        << j.axis.z() << "\" limited=\"true\" range=\"" << j.lower << ' ' << j.upper << "\"/>\n";
    }
    // fullinertia carries its own orientation: the tensor in the body frame, at the COM.
    const Eigen::Matrix3d I = l.inertial.linear() * l.inertia * l.inertial.linear().transpose();
    const Eigen::Vector3d c = l.inertial.translation();
    x << "<inertial pos=\"" << c.x() << ' ' << c.y() << ' ' << c.z() << "\" mass=\"" << l.mass << "\" fullinertia=\""
      << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
    const double friction = p.ground_friction * (has_child[i] ? p.link_friction : p.foot_friction);
    for (const auto& sh : l.shapes) {
      x << "<geom contype=\"1\" conaffinity=\"2\" friction=\"" << friction << " 0 0\" " << pose(sh.origin);
      switch (sh.kind) {
        case sim::ShapeSpec::Kind::box:
          x << " type=\"box\" size=\"" << sh.size.x() / 2 << ' ' << sh.size.y() / 2 << ' ' << sh.size.z() / 2 << '"';
          break;
        case sim::ShapeSpec::Kind::sphere: x << " type=\"sphere\" size=\"" << sh.radius << '"'; break;
        case sim::ShapeSpec::Kind::cylinder:
          x << " type=\"cylinder\" size=\"" << sh.radius << ' ' << sh.length / 2 << '"';
          break;
      }
      x << "/>\n";
    }
    for (std::size_t c : children[i]) self(self, c);
    x << "</body>\n";
  };
  emit(emit, 0);
  x << "</worldbody>\n</mujoco>\n";
  return x.str();
}

struct MujocoTrial {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::vector<mjtNum> settled_qpos, settled_qvel;
  std::array<int, robot::kQuadratotJoints> qpos{}, dof{};
  int root = 0;
  const sim::SimSetup& setup;

  explicit MujocoTrial(const sim::SimSetup& s) : setup(s) {
    const auto file = std::filesystem::temp_directory_path() / "taugait-bench-mujoco.xml";
    std::ofstream(file) << mjcf(s);
    char error[1000] = "";
    model = mj_loadXML(file.c_str(), nullptr, error, sizeof error);
    std::filesystem::remove(file);
    if (!model) throw std::runtime_error(std::string("MuJoCo refused the model: ") + error);
    data = mj_makeData(model);
    for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
      const int id = mj_name2id(model, mjOBJ_JOINT, s.model.joints[j].name.c_str());
      qpos[j] = model->jnt_qposadr[id];
      dof[j] = model->jnt_dofadr[id];
    }
    root = mj_name2id(model, mjOBJ_BODY, s.model.links[0].name.c_str());
    // Settled once, as taugait's trials are: the zero pose held for settle_time.
    std::vector<sim::Ax12Model> servos = make_servos();
    const long settle = std::lround(s.trial.settle_time * s.trial.control_rate);
    for (long t = 0; t < settle; ++t) tick(servos, robot::JointArray(robot::kQuadratotJoints));
    settled_qpos.assign(data->qpos, data->qpos + model->nq);
    settled_qvel.assign(data->qvel, data->qvel + model->nv);
  }
  ~MujocoTrial() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }

  std::vector<sim::Ax12Model> make_servos() const {
    std::vector<sim::Ax12Model> servos;
    for (const auto& j : setup.model.joints) servos.emplace_back(setup.servo, j.lower, j.upper);
    return servos;
  }

  void tick(std::vector<sim::Ax12Model>& servos, const robot::JointArray& goal) {
    for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) servos[j].set_goal(goal[j]);
    for (int s = 0; s < setup.physics.substeps; ++s) {
      for (std::size_t j = 0; j < robot::kQuadratotJoints; ++j) {
        data->qfrc_applied[dof[j]] = servos[j].torque(data->qpos[qpos[j]], data->qvel[dof[j]]);
      }
      mj_step(model, data);
    }
  }

  // The pace from the settled start; the planar distance of the root body.
  double run() {
    mj_resetData(model, data);
    std::copy(settled_qpos.begin(), settled_qpos.end(), data->qpos);
    std::copy(settled_qvel.begin(), settled_qvel.end(), data->qvel);
    mj_forward(model, data);
    const double x0 = data->xpos[3 * root], y0 = data->xpos[3 * root + 1];
    std::vector<sim::Ax12Model> servos = make_servos();
    const long ticks = std::lround(setup.trial.duration * setup.trial.control_rate);
    for (long t = 0; t < ticks; ++t) tick(servos, pace(t));
    return std::hypot(data->xpos[3 * root] - x0, data->xpos[3 * root + 1] - y0);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  sim::SimSetup s = sim::load_sim_setup(std::string(TAUGAIT_SOURCE_DIR) + "/configs");
  s.trial.fall_policy = sim::FallPolicy::ignore;  // both run the whole 6 s
  MujocoTrial mujoco(s);
  long tick = 0;
  const sim::Controller bullet_pace = [&tick](const robot::RobotState&) { return pace(tick++); };
  sim::run_trial(s, bullet_pace);  // settles once (as every worker does on its first trial)
  std::vector<double> bullet_ms, mujoco_ms;
  double bullet_distance = 0, mujoco_distance = 0;
  using clock = std::chrono::steady_clock;
  for (int i = 0; i < trials; ++i) {
    tick = 0;
    auto t0 = clock::now();
    bullet_distance = sim::run_trial(s, bullet_pace).distance;
    bullet_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
    t0 = clock::now();
    mujoco_distance = mujoco.run();
    mujoco_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  const double b = median(bullet_ms), m = median(mujoco_ms);
  std::printf("MuJoCo %s, %d alternating trials of %.1f s at %.0f Hz physics\n", mj_versionString(), trials,
              s.trial.duration, s.trial.control_rate * s.physics.substeps);
  std::printf("taugait Bullet: %7.1f ms per trial (median), %6.1f x real time, distance %.3f m\n", b,
              1000 * s.trial.duration / b, bullet_distance);
  std::printf("MuJoCo:         %7.1f ms per trial (median), %6.1f x real time, distance %.3f m\n", m,
              1000 * s.trial.duration / m, mujoco_distance);
  std::printf("ratio Bullet / MuJoCo: %.2f\n", b / m);
  return 0;
}
