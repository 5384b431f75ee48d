// Golden tests of the genome drawings: the DOT text of a small hand-made CPPN and of its decoded
// substrate. A change in the drawing shows as a diff against tests/unit/golden/; regenerate the
// files with TAUGAIT_UPDATE_GOLDEN=1 after checking the new drawing by eye.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <taugait/evolution/network_dot.hpp>

namespace ev = taugait::evolution;

namespace {

// 5 inputs, 4 outputs (tau-HyperNEAT), one hidden gaussian node, one disabled gene.
ev::Genome small_genome() {
  ev::Genome g;
  g.id = 7;
  g.num_inputs = 5;
  g.num_outputs = 4;
  for (std::uint32_t i = 0; i < 5; ++i) g.nodes.push_back({i, ev::NodeKind::input, ev::Activation::identity});
  for (std::uint32_t i = 5; i < 9; ++i) g.nodes.push_back({i, ev::NodeKind::output, ev::Activation::sigmoid});
  g.nodes.push_back({9, ev::NodeKind::hidden, ev::Activation::gaussian});
  g.connections = {
      {1, 0, 5, 0.75, true},  {2, 2, 5, -1.5, true}, {3, 4, 9, 2.0, true},
      {4, 9, 7, -0.25, true}, {5, 1, 6, 0.5, false}, {6, 3, 8, 1.0, true},
  };
  return g;
}

void expect_golden(const std::string& text, const std::string& name) {
  const std::string path = std::string(TAUGAIT_SOURCE_DIR) + "/tests/unit/golden/" + name;
  if (const char* u = std::getenv("TAUGAIT_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    std::ofstream(path) << text;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << "missing golden file " << path;
  std::ostringstream want;
  want << in.rdbuf();
  EXPECT_EQ(text, want.str()) << "the drawing of " << name << " changed";
}

}  // namespace

TEST(NetworkDot, CppnGolden) {
  expect_golden(ev::cppn_dot(small_genome(), ev::Method::tau_hyperneat, "small"), "cppn_small.dot");
}

TEST(NetworkDot, CppnEdgesShowSignWidthAndDisabledGenes) {
  const std::string dot = ev::cppn_dot(small_genome(), ev::Method::tau_hyperneat);
  EXPECT_NE(dot.find("n0 -> n5 [color=\"#2b6cb0\""), std::string::npos) << "positive: blue";
  EXPECT_NE(dot.find("n2 -> n5 [color=\"#c53030\""), std::string::npos) << "negative: red";
  EXPECT_NE(dot.find("n4 -> n9 [color=\"#2b6cb0\", penwidth=4.50"), std::string::npos) << "the largest |w|: widest";
  EXPECT_NE(dot.find("style=dashed"), std::string::npos) << "the disabled gene";
  EXPECT_NE(dot.find("label=\"gaussian\""), std::string::npos) << "hidden nodes by activation";
  EXPECT_NE(dot.find("label=\"tau hid-out"), std::string::npos) << "outputs named by what they paint";
}

TEST(NetworkDot, SubstrateGolden) {
  ev::SubstrateLayout layout;
  layout.inputs = {{-1, 0, "joint 0"}, {1, 0, "sin"}};
  layout.hidden = {{0, -1, ""}, {0, 1, ""}};
  layout.outputs = {{0, 0, "joint 0"}};
  ev::SubstrateSpec spec;
  spec.num_inputs = 2;
  spec.num_hidden = 2;
  spec.num_outputs = 1;
  spec.max_delay = 10;
  spec.input_hidden = {{0, 0, 0.111, 3}, {1, 1, -0.05, 10}};
  spec.hidden_output = {{1, 0, 0.02, 0}};
  const std::string dot = ev::substrate_dot(spec, layout, ev::Method::tau_hyperneat, "tiny");
  expect_golden(dot, "substrate_tiny.dot");
  EXPECT_NE(dot.find("i1 [label=\"sin\""), std::string::npos);
  EXPECT_NE(dot.find("i0 [label=\"j0\""), std::string::npos);
  EXPECT_NE(dot.find("pos=\"360.0,120.0!\""), std::string::npos) << "hidden cell (0, 1) in the second panel";
  EXPECT_NE(dot.find("label=\"10\""), std::string::npos) << "the delay of a tau link";
  EXPECT_EQ(ev::substrate_dot(spec, layout, ev::Method::hyperneat).find("label=\"10\""), std::string::npos)
      << "HyperNEAT has no delays to show";
}
