#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/genome.hpp>
#include <taugait/evolution/innovation_record.hpp>

using namespace taugait::evolution;

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {
// 2 inputs (0, 1), 1 output (2), hidden 3: 0->2, 1->3, 3->2
Genome small() {
  Genome g;
  g.id = 9;
  g.num_inputs = 2;
  g.num_outputs = 1;
  g.nodes = {{0, NodeKind::input, Activation::identity},
             {1, NodeKind::input, Activation::identity},
             {2, NodeKind::output, Activation::sigmoid},
             {3, NodeKind::hidden, Activation::gaussian}};
  g.connections = {{0, 0, 2, 0.5, true}, {1, 1, 3, -1.0, true}, {2, 3, 2, 2.0, false}};
  return g;
}
std::string defect(const Genome& g) {
  try {
    validate(g);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(valid)";
}
}  // namespace

TEST(Genome, ValidGenomePasses) {
  EXPECT_EQ(defect(small()), "(valid)");
  EXPECT_NO_THROW(validate(small(), 2u, 1u));
}

TEST(Genome, EveryDefectIsNamed) {
  auto g = small();
  g.connections.push_back({3, 2, 3, 1.0, true});  // 2 -> 3 -> 2
  EXPECT_NE(defect(g).find("has a cycle"), std::string::npos);
  g = small();
  g.connections[1].target = 7;
  EXPECT_NE(defect(g).find("dangling target 7"), std::string::npos);
  g = small();
  g.connections[2].innovation = 1;
  EXPECT_NE(defect(g).find("duplicate innovation 1"), std::string::npos);
  g = small();
  g.connections[0].weight = std::nan("");
  EXPECT_NE(defect(g).find("non-finite weight"), std::string::npos);
  g = small();
  g.connections[0].target = 1;
  EXPECT_NE(defect(g).find("leads into input 1"), std::string::npos);
  g = small();
  g.nodes.push_back({3, NodeKind::hidden, Activation::sine});
  EXPECT_NE(defect(g).find("duplicate node id 3"), std::string::npos);
  g = small();
  g.connections.push_back({5, 0, 2, 1.0, true});
  EXPECT_NE(defect(g).find("duplicates the link 0 -> 2"), std::string::npos);
  g = small();
  g.nodes[2].kind = NodeKind::hidden;
  EXPECT_NE(defect(g).find("wrong kind"), std::string::npos);
  EXPECT_THAT([&] { validate(small(), 5u, 4u); }, ThrowsMessage<InvalidInput>(HasSubstr("has 2 inputs, expected 5")));
}

TEST(Genome, ReachesFollowsLinks) {
  const auto g = small();
  EXPECT_TRUE(g.reaches(1, 2));  // 1 -> 3 -> 2 (disabled links count: they may be re-enabled)
  EXPECT_FALSE(g.reaches(2, 1));
  EXPECT_TRUE(g.reaches(3, 3));
}

TEST(InnovationRecord, SameStructuralChangeSameNumber) {
  InnovationRecord r(10, 100);
  const auto a = r.connection(0, 5);
  const auto b = r.connection(1, 5);
  EXPECT_EQ(a, 100u);
  EXPECT_EQ(b, 101u);
  EXPECT_EQ(r.connection(0, 5), a);  // forever, not only within a generation
  const auto n1 = r.split_node(0, 5);
  EXPECT_EQ(n1, 10u);
  EXPECT_EQ(r.split_node(0, 5), n1);  // the same split anywhere gives the same node
  EXPECT_EQ(r.split_node(1, 5), 11u);
  EXPECT_EQ(r.connection(0, n1), 102u);
  EXPECT_EQ(r.next_innovation(), 103u);
  EXPECT_EQ(*r.find_connection(1, 5), b);
  EXPECT_EQ(r.find_connection(5, 0), nullptr);
}
