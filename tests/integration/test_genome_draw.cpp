// `taugait genome draw`: a committed champion's CPPN and substrate as SVG through Graphviz, and
// the refusals a user can meet.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "process.hpp"

using taugait::test::Process;
using taugait::test::taugait_bin;
using namespace std::chrono_literals;

namespace {

const std::string kChampion =
    std::string(TAUGAIT_SOURCE_DIR) + "/docs/results/paper-study/tau-hyperneat-2/champion.genome.yaml";

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(GenomeDraw, TheCppnAndTheSubstrateBecomeSvg) {
  const std::string cppn = ::testing::TempDir() + "cppn.svg", substrate = ::testing::TempDir() + "substrate.svg";
  Process a({taugait_bin(), "genome", "draw", kChampion, "-o", cppn});
  ASSERT_EQ(a.wait(60s), std::optional<int>(0)) << a.err();
  const std::string svg = read(cppn);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("0 hidden nodes"), std::string::npos) << "the title counts the CPPN's growth";
  EXPECT_NE(svg.find(">tau in&#45;hid<"), std::string::npos) << "outputs named by what they paint";
  Process b({taugait_bin(), "genome", "draw", kChampion, "--substrate", "-o", substrate});
  ASSERT_EQ(b.wait(60s), std::optional<int>(0)) << b.err();
  const std::string sub = read(substrate);
  EXPECT_NE(sub.find("<svg"), std::string::npos);
  EXPECT_NE(sub.find("links expressed"), std::string::npos);
  EXPECT_NE(sub.find("delay"), std::string::npos) << "delays in the tooltips";
  EXPECT_NE(read(::testing::TempDir() + "substrate.dot").find("digraph substrate"), std::string::npos);
}

TEST(GenomeDraw, AnUnknownFormatIsRefusedByName) {
  Process p({taugait_bin(), "genome", "draw", kChampion, "-o", ::testing::TempDir() + "x.jpeg"});
  ASSERT_EQ(p.wait(30s), std::optional<int>(1));
  EXPECT_NE(p.err().find("x.jpeg"), std::string::npos) << p.err();
}
