// The substrate generator: the Quadratot's URDF gives the committed layout cell for cell (so
// every committed champion decodes to the same network), a hexapod's URDF gives the layout the
// rules describe, the file it writes reads back to the same values, and bad input is named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate_file.hpp>
#include <taugait/gait/substrate_generator.hpp>
#include <taugait/robot/robot.hpp>
#include <taugait/sim/kinematic_tree.hpp>

using namespace taugait;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;
namespace ev = taugait::evolution;

namespace {

const fs::path kSource(TAUGAIT_SOURCE_DIR);

std::vector<std::string> quadratot_joints() {
  return {std::begin(robot::kQuadratotJointNames), std::end(robot::kQuadratotJointNames)};
}

gait::SubstrateView quadratot_view() {
  gait::SubstrateView v;
  v.right = gait::parse_axis("-x");
  v.up = gait::parse_axis("+y");
  return v;
}

void expect_same_cells(const std::vector<ev::SubstrateCell>& a, const std::vector<ev::SubstrateCell>& b,
                       const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << what << "[" << i << "]";
    EXPECT_EQ(a[i].y, b[i].y) << what << "[" << i << "]";
    EXPECT_EQ(a[i].role, b[i].role) << what << "[" << i << "]";
  }
}

void expect_same_links(const std::vector<ev::SubstrateLink>& a, const std::vector<ev::SubstrateLink>& b,
                       const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].source, b[i].source) << what;
    EXPECT_EQ(a[i].target, b[i].target) << what;
    EXPECT_EQ(a[i].weight, b[i].weight) << what;
    EXPECT_EQ(a[i].delay, b[i].delay) << what;
  }
}

// A hexapod in REP 103 (x forward, y left): six legs of coxa, femur and tibia at x = 0.12, 0,
// -0.12 and y = +-0.08, each with a foot on a fixed joint, and a head pan joint on the midline.
// `middle_left_x` moves the middle left leg (to make two legs level).
std::string hexapod_urdf(double middle_left_x = 0.0) {
  std::string links = "<link name=\"body\"/>\n<link name=\"head\"/>\n", joints;
  joints +=
      "<joint name=\"head_pan\" type=\"revolute\"><parent link=\"body\"/><child link=\"head\"/>"
      "<origin xyz=\"0.15 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
      "</joint>\n";
  const std::vector<std::pair<std::string, std::pair<double, double>>> legs{
      {"l1", {0.12, 0.08}},  {"l2", {middle_left_x, 0.08}}, {"l3", {-0.12, 0.08}},
      {"r1", {0.12, -0.08}}, {"r2", {0.0, -0.08}},          {"r3", {-0.12, -0.08}}};
  auto joint = [](const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  double x, double y) {
    return fmt::format(
        "<joint name=\"{}\" type=\"{}\"><parent link=\"{}\"/><child link=\"{}\"/><origin xyz=\"{} {} 0\"/>"
        "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n",
        name, type, parent, child, x, y);
  };
  for (const auto& [leg, at] : legs) {
    const double side = at.second > 0 ? 1 : -1;
    for (const char* part : {"coxa", "femur", "tibia", "foot"})
      links += fmt::format("<link name=\"{}_{}\"/>\n", leg, part);
    joints += joint(leg + "_coxa", "revolute", "body", leg + "_coxa", at.first, at.second);
    joints += joint(leg + "_femur", "revolute", leg + "_coxa", leg + "_femur", 0, side * 0.04);
    joints += joint(leg + "_tibia", "revolute", leg + "_femur", leg + "_tibia", 0, side * 0.08);
    joints += joint(leg + "_foot", "fixed", leg + "_tibia", leg + "_foot", 0, side * 0.1);
  }
  return "<?xml version=\"1.0\"?>\n<robot name=\"hexapod\">\n" + links + joints + "</robot>\n";
}

std::vector<std::string> hexapod_joints() {
  std::vector<std::string> order;
  for (const char* leg : {"l1", "l2", "l3", "r1", "r2", "r3"})
    for (const char* part : {"coxa", "femur", "tibia"}) order.push_back(std::string(leg) + "_" + part);
  order.emplace_back("head_pan");
  return order;
}

std::vector<std::string> roles(const std::vector<ev::SubstrateCell>& cells) {
  std::vector<std::string> out;
  for (const auto& c : cells) out.push_back(c.role);
  return out;
}

}  // namespace

TEST(SubstrateGenerator, TheQuadratotsUrdfGivesTheCommittedLayoutCellForCell) {
  const auto tree = sim::load_kinematic_tree(kSource / "configs/robot/quadratot.urdf");
  const gait::GeneratedSubstrate g = gait::generate_substrate(tree, quadratot_joints(), quadratot_view());
  const ev::SubstrateLayout committed = ev::load_substrate_layout(kSource / "configs/substrate/quadratot.yaml");
  expect_same_cells(g.inputs, committed.inputs, "inputs");
  expect_same_cells(g.hidden, committed.hidden, "hidden");
  expect_same_cells(g.outputs, committed.outputs, "outputs");
  EXPECT_EQ(g.rows, 4u);
  using L = std::vector<std::string>;
  EXPECT_THAT(g.left_legs, ElementsAre(L{"upper_left_hip", "upper_left_knee"}, L{"lower_left_hip", "lower_left_knee"}));
  EXPECT_THAT(g.right_legs,
              ElementsAre(L{"upper_right_hip", "upper_right_knee"}, L{"lower_right_hip", "lower_right_knee"}));
  EXPECT_THAT(g.middle, ElementsAre("midline"));
  // The hand-drawn layout, read against the URDF, shows the robot from below.
  EXPECT_TRUE(g.mirrored);
}

// Every committed champion, in its study's own configs: the generated cells give the network
// its study decoded, link for link.
TEST(SubstrateGenerator, EveryCommittedChampionDecodesToTheSameNetwork) {
  int champions = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "docs/results")) {
    if (entry.path().filename() != "champion.genome.yaml") continue;
    fs::path configs;
    for (fs::path d = entry.path().parent_path(); d != kSource && configs.empty(); d = d.parent_path())
      if (fs::exists(d / "configs/substrate/quadratot.yaml")) configs = d / "configs";
    if (configs.empty()) continue;  // a run kept without its study's configs
    const ev::GenomeFile file = ev::load_genome(entry.path());
    if (file.method.empty()) continue;
    const ev::SubstrateLayout committed = ev::load_substrate_layout(configs / "substrate/quadratot.yaml");
    const gait::GeneratedSubstrate g = gait::generate_substrate(
        sim::load_kinematic_tree(configs / "robot/quadratot.urdf"), quadratot_joints(), quadratot_view());
    ev::SubstrateLayout generated = committed;
    generated.inputs = g.inputs;
    generated.hidden = g.hidden;
    generated.outputs = g.outputs;
    const ev::Method method = ev::method_from_name(file.method);
    const ev::SubstrateSpec a = ev::decode(file.genome, method, committed),
                            b = ev::decode(file.genome, method, generated);
    const std::string what = entry.path().lexically_relative(kSource).string();
    expect_same_links(a.input_hidden, b.input_hidden, what);
    expect_same_links(a.hidden_output, b.hidden_output, what);
    EXPECT_EQ(a.max_delay, b.max_delay) << what;
    EXPECT_EQ(a.leak, b.leak) << what;
    ++champions;
  }
  EXPECT_GE(champions, 100) << champions;  // paper-12 alone has 24
}

TEST(SubstrateGenerator, TheWrittenLayoutReadsBackToTheSameValues) {
  ev::SubstrateLayout l = ev::load_substrate_layout(kSource / "configs/substrate/quadratot.yaml");
  l.tick_rate = 160 + 1.0 / 3;  // not a short decimal
  l.oscillator = false;
  l.max_delay_ticks = 7;
  const std::string text = ev::format_substrate_layout(l, "a header\n\nof two lines");
  EXPECT_THAT(text, HasSubstr("# a header\n#\n# of two lines\n"));
  const ev::SubstrateLayout back = ev::parse_substrate_layout(text, "written");
  expect_same_cells(back.inputs, l.inputs, "inputs");
  expect_same_cells(back.hidden, l.hidden, "hidden");
  expect_same_cells(back.outputs, l.outputs, "outputs");
  EXPECT_EQ(back.weight_threshold, l.weight_threshold);
  EXPECT_EQ(back.max_weight, l.max_weight);
  EXPECT_EQ(back.max_delay_ticks, 7u);
  EXPECT_EQ(back.leak_ticks, l.leak_ticks);
  EXPECT_EQ(back.tick_rate, 160 + 1.0 / 3);
  EXPECT_EQ(back.gait_frequency, l.gait_frequency);
  EXPECT_FALSE(back.oscillator);
  EXPECT_EQ(back.add_distance_input, l.add_distance_input);
  EXPECT_EQ(back.squash_inputs, l.squash_inputs);
}

TEST(SubstrateGenerator, AHexapodGetsThreeLegsASideFrontToBackAndItsHeadInTheMiddle) {
  const auto tree = sim::parse_kinematic_tree(hexapod_urdf(), "hexapod");
  const gait::GeneratedSubstrate g = gait::generate_substrate(tree, hexapod_joints());  // REP 103, seen from above
  EXPECT_FALSE(g.mirrored);
  EXPECT_EQ(g.rows, 9u);
  ASSERT_EQ(g.hidden.size(), 27u);
  EXPECT_EQ(g.outputs.size(), 19u);
  // Left column: front leg first joint on top, middle leg too, back leg first joint at the bottom.
  EXPECT_THAT(roles(g.inputs),
              ElementsAre("joint 0", "joint 1", "joint 2", "joint 3", "joint 4", "joint 5", "joint 8", "joint 7",
                          "joint 6", "sin", "joint 18", "cos", "joint 9", "joint 10", "joint 11", "joint 12",
                          "joint 13", "joint 14", "joint 17", "joint 16", "joint 15"));
  // Columns left to right, rows top to bottom on the 1e-4 grid, toward the centre.
  EXPECT_EQ(g.inputs.front().x, -0.3536);
  EXPECT_EQ(g.inputs.front().y, 0.3536);
  EXPECT_EQ(g.inputs[1].y, 0.2652);
  EXPECT_EQ(g.inputs[4].y, 0.0);
  EXPECT_EQ(g.inputs[8].y, -0.3536);
  EXPECT_EQ(g.inputs[9].x, 0.0);
  EXPECT_EQ(g.inputs.back().x, 0.3536);
  EXPECT_THAT(g.middle, ElementsAre("head_pan"));
  EXPECT_EQ(g.left_legs.front(), (std::vector<std::string>{"l1_coxa", "l1_femur", "l1_tibia"}));  // the foot is fixed
}

TEST(SubstrateGenerator, AJointOrderThatDoesNotMatchTheUrdfIsNamed) {
  const auto tree = sim::parse_kinematic_tree(hexapod_urdf(), "hexapod");
  auto order = hexapod_joints();
  order.pop_back();
  EXPECT_THAT([&] { (void)gait::generate_substrate(tree, order); },
              ThrowsMessage<BadInput>(HasSubstr("the URDF's movable joint 'head_pan' is not in it")));
  order.emplace_back("tail");
  EXPECT_THAT([&] { (void)gait::generate_substrate(tree, order); },
              ThrowsMessage<BadInput>(HasSubstr("'tail' (joint 18) is not a joint of the URDF")));
  order.back() = "l1_foot";
  EXPECT_THAT([&] { (void)gait::generate_substrate(tree, order); },
              ThrowsMessage<BadInput>(HasSubstr("'l1_foot' (joint 18) is a fixed joint")));
  order.back() = "l1_coxa";
  EXPECT_THAT([&] { (void)gait::generate_substrate(tree, order); },
              ThrowsMessage<BadInput>(HasSubstr("'l1_coxa' is named twice (joints 0 and 18)")));
}

TEST(SubstrateGenerator, LevelLegsAndBadViewsAreRefused) {
  EXPECT_THAT([&] { (void)gait::generate_substrate(sim::parse_kinematic_tree(hexapod_urdf(0.12)), hexapod_joints()); },
              ThrowsMessage<BadInput>(HasSubstr("the legs of 'l1_coxa' and 'l2_coxa' are level on the left side")));
  const auto tree = sim::parse_kinematic_tree(hexapod_urdf());
  gait::SubstrateView v;
  v.up = v.right;
  EXPECT_THAT([&] { (void)gait::generate_substrate(tree, hexapod_joints(), v); },
              ThrowsMessage<BadInput>(HasSubstr("must be orthogonal")));
  v.up = Eigen::Vector3d(0, 0, 1);
  EXPECT_THAT([&] { (void)gait::generate_substrate(tree, hexapod_joints(), v); },
              ThrowsMessage<BadInput>(HasSubstr("horizontal unit axes")));
  EXPECT_THAT([] { (void)gait::parse_axis("+z"); }, ThrowsMessage<BadInput>(HasSubstr("'+z' is not an axis")));
  EXPECT_THAT([] { (void)gait::parse_axis("forward"); }, ThrowsMessage<BadInput>(HasSubstr("is not an axis")));
  EXPECT_THAT([] { (void)sim::parse_kinematic_tree("<robot", "broken.urdf"); },
              ThrowsMessage<BadInput>(HasSubstr("broken.urdf: not a valid URDF")));
}
