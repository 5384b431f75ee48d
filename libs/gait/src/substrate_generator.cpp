#include <taugait/gait/substrate_generator.hpp>

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <taugait/errors/errors.hpp>

namespace taugait::gait {

namespace {

constexpr double kSameSpot = 1e-6;  // m: closer than this, two places are one

struct Leg {
  std::vector<int> joints;  // first joint first
  double lateral = 0, height = 0;
};

// The movable joints directly below `link`: fixed joints are looked through, not counted.
std::vector<int> movable_below(const sim::KinematicTree& tree, int link) {
  std::vector<int> out;
  for (int j : tree.child_joints(link)) {
    const sim::TreeJoint& joint = tree.joints[static_cast<std::size_t>(j)];
    if (joint.movable) {
      out.push_back(j);
    } else {
      const auto deeper = movable_below(tree, joint.child_link);
      out.insert(out.end(), deeper.begin(), deeper.end());
    }
  }
  return out;
}

// The chain of movable joints from `first` down, if the tree below `first` is a chain (no
// branching); empty otherwise.
std::vector<int> chain_from(const sim::KinematicTree& tree, int first) {
  std::vector<int> chain{first};
  for (;;) {
    const auto next = movable_below(tree, tree.joints[static_cast<std::size_t>(chain.back())].child_link);
    if (next.empty()) return chain;
    if (next.size() > 1) return {};
    chain.push_back(next.front());
  }
}

void check_view(const SubstrateView& v) {
  auto unit_horizontal = [](const Eigen::Vector3d& a) {
    return a.allFinite() && std::abs(a.norm() - 1) < 1e-9 && std::abs(a.z()) < 1e-9;
  };
  if (!unit_horizontal(v.right) || !unit_horizontal(v.up))
    throw BadInput("substrate view: 'right' and 'up' must be horizontal unit axes of the model frame (z = 0)");
  if (std::abs(v.right.dot(v.up)) > 1e-9) throw BadInput("substrate view: 'right' and 'up' must be orthogonal");
  if (!(v.extent > 0) || !(v.extent <= 100)) throw BadInput("substrate view: the extent must be in (0, 100]");
}

// The joint index of every movable joint, from the servo order; checks that the two agree.
std::map<int, std::size_t> servo_index(const sim::KinematicTree& tree, const std::vector<std::string>& order) {
  std::map<int, std::size_t> index;
  for (std::size_t n = 0; n < order.size(); ++n) {
    const int j = tree.find_joint(order[n]);
    if (j < 0) throw BadInput(fmt::format("joint order: '{}' (joint {}) is not a joint of the URDF", order[n], n));
    if (!tree.joints[static_cast<std::size_t>(j)].movable)
      throw BadInput(fmt::format("joint order: '{}' (joint {}) is a fixed joint", order[n], n));
    if (!index.emplace(j, n).second)
      throw BadInput(fmt::format("joint order: '{}' is named twice (joints {} and {})", order[n], index.at(j), n));
  }
  for (std::size_t j = 0; j < tree.joints.size(); ++j)
    if (tree.joints[j].movable && !index.count(static_cast<int>(j)))
      throw BadInput(fmt::format("joint order: the URDF's movable joint '{}' is not in it", tree.joints[j].name));
  if (index.empty()) throw BadInput("the URDF has no movable joint: there is nothing to lay out");
  return index;
}

// Coordinate k of n evenly spaced over [extent, -extent] on a 1e-4 grid, rounded toward 0.
double grid_coordinate(long units, std::size_t k, std::size_t n) {
  if (n < 2) return 0.0;
  const long span = static_cast<long>(n) - 1, step = span - 2 * static_cast<long>(k);
  const long on_grid = units * step / span;  // integer division on purpose: toward 0
  return static_cast<double>(on_grid) / 1e4;
}

}  // namespace

Eigen::Vector3d parse_axis(const std::string& text) {
  std::string t = text;
  double sign = 1;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1 : 1;
    t.erase(0, 1);
  }
  if (t == "x") return sign * Eigen::Vector3d::UnitX();
  if (t == "y") return sign * Eigen::Vector3d::UnitY();
  throw BadInput("'" + text +
                 "' is not an axis: give +x, -x, +y or -y (x and y mean +x and +y); the drawing is a view from above");
}

GeneratedSubstrate generate_substrate(const sim::KinematicTree& tree, const std::vector<std::string>& joint_order,
                                      const SubstrateView& view) {
  check_view(view);
  const std::map<int, std::size_t> servo = servo_index(tree, joint_order);

  // Legs and body joints, walking down from the root.
  std::vector<Leg> legs;
  std::vector<int> body;
  std::vector<int> frontier{0};
  while (!frontier.empty()) {
    const int link = frontier.back();
    frontier.pop_back();
    for (int j : movable_below(tree, link)) {
      const auto chain = chain_from(tree, j);
      if (chain.empty()) {
        body.push_back(j);
        frontier.push_back(tree.joints[static_cast<std::size_t>(j)].child_link);
        continue;
      }
      const Eigen::Vector3d& p = tree.joints[static_cast<std::size_t>(j)].position;
      legs.push_back({chain, p.dot(view.right), p.dot(view.up)});
    }
  }

  // The columns: legs by side, front to back; the middle holds the body joints and the legs
  // rooted on the midline, by height.
  std::vector<Leg> left, right;
  for (const Leg& l : legs) {
    if (l.lateral < -kSameSpot) {
      left.push_back(l);
    } else if (l.lateral > kSameSpot) {
      right.push_back(l);
    } else {
      body.insert(body.end(), l.joints.begin(), l.joints.end());
    }
  }
  auto name = [&](int j) { return tree.joints[static_cast<std::size_t>(j)].name; };
  auto front_to_back = [&](std::vector<Leg>& side, const char* which) {
    std::stable_sort(side.begin(), side.end(), [](const Leg& a, const Leg& b) { return a.height > b.height; });
    for (std::size_t k = 1; k < side.size(); ++k)
      if (side[k - 1].height - side[k].height < kSameSpot)
        throw BadInput(
            fmt::format("the legs of '{}' and '{}' are level on the {} side: the generator cannot order "
                        "them front to back (write the substrate layout by hand)",
                        name(side[k - 1].joints.front()), name(side[k].joints.front()), which));
  };
  front_to_back(left, "left");
  front_to_back(right, "right");
  std::stable_sort(body.begin(), body.end(), [&](int a, int b) {
    return tree.joints[static_cast<std::size_t>(a)].position.dot(view.up) >
           tree.joints[static_cast<std::size_t>(b)].position.dot(view.up);
  });

  // Each column top to bottom: "joint N", "sin", "cos".
  auto role = [&](int j) { return fmt::format("joint {}", servo.at(j)); };
  auto side_column = [&](const std::vector<Leg>& side) {
    std::vector<std::string> cells;
    for (std::size_t k = 0; k < side.size(); ++k) {
      std::vector<int> joints = side[k].joints;
      if (2 * k >= side.size()) std::reverse(joints.begin(), joints.end());  // back half: first joint at the bottom
      for (int j : joints) cells.push_back(role(j));
    }
    return cells;
  };
  std::vector<std::string> middle{"sin"};
  for (int j : body) middle.push_back(role(j));
  middle.emplace_back("cos");
  const std::vector<std::vector<std::string>> columns{side_column(left), middle, side_column(right)};

  GeneratedSubstrate out;
  for (const auto& c : columns) out.rows = std::max(out.rows, c.size());
  const long units = std::lround(view.extent * 1e4);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const double x = grid_coordinate(units, columns.size() - 1 - c, columns.size());  // left to right
    for (std::size_t r = 0; r < out.rows; ++r) {
      const double y = grid_coordinate(units, r, out.rows);
      const std::string what = r < columns[c].size() ? columns[c][r] : "";
      out.hidden.push_back({x, y, ""});
      if (what.empty()) continue;
      out.inputs.push_back({x, y, what});
      if (what != "sin" && what != "cos") out.outputs.push_back({x, y, what});
    }
  }
  out.mirrored = view.right.cross(view.up).z() < 0;
  auto names = [&](const std::vector<Leg>& side) {
    std::vector<std::vector<std::string>> n;
    for (const Leg& l : side) {
      n.emplace_back();
      for (int j : l.joints) n.back().push_back(name(j));
    }
    return n;
  };
  out.left_legs = names(left);
  out.right_legs = names(right);
  for (int j : body) out.middle.push_back(name(j));
  return out;
}

}  // namespace taugait::gait
