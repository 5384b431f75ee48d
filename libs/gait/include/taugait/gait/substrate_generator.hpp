// A substrate layout for any robot, drawn from its URDF the way the paper drew the Quadratot's
// (a grid of the joints seen from above) instead of written by hand:
//   - the joint tree splits into legs (chains of movable joints that end the tree) and body
//     joints (the rest, e.g. the Quadratot's midline joint);
//   - three columns: the legs whose first joint lies left of the midline, the middle (sin, the
//     body joints and any leg rooted on the midline, cos), the legs right of it;
//   - in a side column the legs go front (top) to back, each leg's joints in consecutive rows,
//     its first joint on the outer row: first joint on top for the front half of the legs,
//     at the bottom for the back half, so the drawing is symmetric front to back;
//   - rows and columns evenly spaced over [-extent, extent] on a 1e-4 grid, rounded toward the
//     centre (the paper's 0.3536 / 0.1178);
//   - cells in column-major order, top to bottom: the inputs are the filled cells, the hidden
//     layer is every cell, the outputs the joint cells.
// Applied to configs/robot/quadratot.urdf with the Quadratot's view this gives exactly the cells
// of configs/substrate/quadratot.yaml (tests/unit/test_substrate_generator.cpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include <taugait/evolution/substrate.hpp>
#include <taugait/sim/kinematic_tree.hpp>

namespace taugait::gait {

struct SubstrateView {
  // The model-frame directions that point right and up in the drawing: horizontal (z = 0),
  // orthogonal, unit. The default reads the URDF as REP 103 (x forward, y left) seen from above;
  // the Quadratot's URDF needs right -x, up +y.
  Eigen::Vector3d right = -Eigen::Vector3d::UnitY();
  Eigen::Vector3d up = Eigen::Vector3d::UnitX();
  double extent = 0.3536;  // the outer columns and rows lie at +-extent
};

struct GeneratedSubstrate {
  std::vector<evolution::SubstrateCell> inputs, hidden, outputs;
  std::size_t rows = 0;  // of the grid; it has 3 columns
  // right x up points down (-z): the drawing shows the robot seen from below, a mirror image
  // of the top view (harmless to HyperNEAT, whose geometry it mirrors, but worth knowing).
  bool mirrored = false;
  // What the generator found, for its report: each leg's joints (first joint first), left
  // column then right, top to bottom; and the middle column's joints, top to bottom.
  std::vector<std::vector<std::string>> left_legs, right_legs;
  std::vector<std::string> middle;
};

// `joint_order` is the robot's joints in servo order: the role "joint N" is joint_order[N]. It
// must name every movable joint of `tree` once, and nothing else. BadInput names what is wrong:
// a joint unknown, fixed, repeated or left out; a view whose axes are not horizontal, orthogonal
// unit vectors; two legs of one side at the same height; a robot without movable joints.
GeneratedSubstrate generate_substrate(const sim::KinematicTree& tree, const std::vector<std::string>& joint_order,
                                      const SubstrateView& view = {});

// "+x", "-x", "+y", "-y" ("x" is "+x"): a horizontal unit axis of the model frame. BadInput otherwise.
Eigen::Vector3d parse_axis(const std::string& text);

}  // namespace taugait::gait
