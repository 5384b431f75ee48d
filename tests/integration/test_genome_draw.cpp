// `taugait genome draw`: a committed champion's CPPN and substrate as SVG through Graphviz, and
// the refusals a user can meet.
#include <gtest/gtest.h>

#include <filesystem>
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

// The DOT text goes where -o says for .dot and .gv; an unknown format writes nothing at all.
TEST(GenomeDraw, DotTextGoesWhereItIsToldAndARefusalWritesNothing) {
  namespace fs = std::filesystem;
  const fs::path gv = fs::path(::testing::TempDir()) / "drawn.gv", dot = fs::path(::testing::TempDir()) / "drawn.dot";
  fs::remove(gv);
  fs::remove(dot);
  Process p({taugait_bin(), "genome", "draw", kChampion, "-o", gv.string()});
  ASSERT_EQ(p.wait(30s), std::optional<int>(0)) << p.err();
  EXPECT_NE(read(gv.string()).find("digraph"), std::string::npos);
  EXPECT_FALSE(fs::exists(dot)) << "a .gv output wrote a .dot beside it";
  const fs::path notes = fs::path(::testing::TempDir()) / "notes.yaml",
                 beside = fs::path(::testing::TempDir()) / "notes.dot";
  std::ofstream(beside) << "kept";
  Process q({taugait_bin(), "genome", "draw", kChampion, "-o", notes.string()});
  EXPECT_EQ(q.wait(30s), std::optional<int>(1));
  EXPECT_NE(q.err().find("give a .dot, .gv, .svg, .png or .pdf file"), std::string::npos) << q.err();
  EXPECT_EQ(read(beside.string()), "kept") << "a refused output overwrote the .dot beside it";
  EXPECT_FALSE(fs::exists(notes));
}

// Another robot's layout (docs/hexapod.md): a genome decoded onto the hexapod's 3 x 9 grid draws
// its 20 inputs, 27 hidden cells and 18 outputs, none of them on top of another. The CPPN does not
// depend on the robot, so the Quadratot's champion serves as the genome.
TEST(GenomeDraw, TheHexapodsSubstrateIsDrawnFromItsOwnLayout) {
  const std::string dot = ::testing::TempDir() + "hexapod.dot";
  Process p({taugait_bin(), "genome", "draw", kChampion, "--substrate", "--layout",
             std::string(TAUGAIT_SOURCE_DIR) + "/configs/robots/hexapod/substrate.yaml", "-o", dot});
  ASSERT_EQ(p.wait(60s), std::optional<int>(0)) << p.err();
  const std::string text = read(dot);
  EXPECT_NE(text.find("i19 [label="), std::string::npos);
  EXPECT_EQ(text.find("i20 [label="), std::string::npos);
  EXPECT_NE(text.find("h26 [label="), std::string::npos);
  EXPECT_NE(text.find("o17 [label=\"j15\""), std::string::npos) << "the rear right coxa, bottom right";
  // Rows of the 9-row grid at least 28 pt apart: the first two inputs, j0 and j1.
  const auto y_of = [&](const std::string& node) {
    const auto at = text.find(node + " [label=");
    const auto pos = text.find("pos=\"", at) + 5;
    return std::stod(text.substr(text.find(',', pos) + 1));
  };
  EXPECT_GE(y_of("i0") - y_of("i1"), 28.0);
  Process bad({taugait_bin(), "genome", "draw", kChampion, "--substrate", "--layout",
               std::string(TAUGAIT_SOURCE_DIR) + "/configs/sim/trial.yaml", "-o", dot});
  EXPECT_NE(bad.wait(60s).value_or(0), 0);
  EXPECT_NE(bad.err().find("trial.yaml"), std::string::npos) << bad.err();
}
