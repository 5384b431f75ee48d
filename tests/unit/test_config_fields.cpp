// The servo and physics configs' one field list (visit_fields): what the loader reads is what a
// writer writes and what keys the settled-state cache, field for field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <taugait/config/field_visitor.hpp>
#include <taugait/sim/sim_config.hpp>
#include <taugait/sim/trial.hpp>

using namespace taugait;
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

// Moves field `which` (in list order) to another value within its range; counts the fields.
struct NudgeOne {
  int which;
  int seen = 0;
  void number(const char*, double& f, double lo, double hi) {
    if (seen++ == which) f = f + (hi - lo) / 1e4 <= hi ? f + (hi - lo) / 1e4 : lo;
  }
  void integer(const char*, int& f, int lo, int hi) {
    if (seen++ == which) f = f < hi ? f + 1 : lo;
  }
  void flag(const char*, bool& f) {
    if (seen++ == which) f = !f;
  }
  template <class E>
  void choice(const char*, E& f, const std::map<std::string, E>& options) {
    if (seen++ == which)
      for (const auto& [name, value] : options)
        if (value != f) {
          f = value;
          return;
        }
  }
  void index_lists(const char*, std::vector<std::vector<int>>& f, int max) {
    if (seen++ == which) f = {{0}, {1, max}};
  }
};

template <class P>
int field_count() {
  P p;
  NudgeOne count{-1};
  visit_fields(count, p);
  return count.seen;
}

template <class P>
std::string yaml_of(const P& p) {
  YAML::Node map(YAML::NodeType::Map);
  config::WriteFields write{map};
  visit_fields(write, p);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << map;
  return out.c_str();
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  std::ofstream(p) << text << "\n";
  return p;
}

bool same(const sim::ServoParams& a, const sim::ServoParams& b) {
  return yaml_of(a) == yaml_of(b);
}
bool same(const sim::PhysicsParams& a, const sim::PhysicsParams& b) {
  return yaml_of(a) == yaml_of(b);
}

}  // namespace

TEST(ConfigFields, EveryServoAndPhysicsFieldIsReadBackAsWritten) {
  EXPECT_EQ(field_count<sim::ServoParams>(), 12);
  EXPECT_EQ(field_count<sim::PhysicsParams>(), 17);
  for (int i = 0; i < field_count<sim::ServoParams>(); ++i) {
    sim::ServoParams p;
    NudgeOne nudge{i};
    visit_fields(nudge, p);
    ASSERT_FALSE(same(p, sim::ServoParams{})) << "field " << i;
    const sim::ServoParams read = sim::load_servo_params(write_file("servo_fields.yaml", yaml_of(p)).string());
    EXPECT_TRUE(same(read, p)) << "servo field " << i << ":\n" << yaml_of(p) << "read as\n" << yaml_of(read);
  }
  for (int i = 0; i < field_count<sim::PhysicsParams>(); ++i) {
    sim::PhysicsParams p;
    NudgeOne nudge{i};
    visit_fields(nudge, p);
    const sim::PhysicsParams read = sim::load_physics_params(write_file("physics_fields.yaml", yaml_of(p)).string());
    EXPECT_TRUE(same(read, p)) << "physics field " << i << ":\n" << yaml_of(p);
  }
}

TEST(ConfigFields, EveryTrialFieldIsReadBackAsWritten) {
  EXPECT_EQ(field_count<sim::TrialParams>(), 22);
  for (int i = 0; i < field_count<sim::TrialParams>(); ++i) {
    sim::TrialParams p;
    NudgeOne nudge{i};
    visit_fields(nudge, p);
    if (!p.distance_cap) p.combine = sim::FitnessCombination::product;  // what the loader asks of it
    ASSERT_NE(yaml_of(p), yaml_of(sim::TrialParams{})) << "field " << i;
    const sim::TrialParams read = sim::parse_trial_params(yaml_of(p), "nudged trial.yaml");
    EXPECT_EQ(yaml_of(read), yaml_of(p)) << "trial field " << i;
  }
}

TEST(ConfigFields, EveryServoAndPhysicsFieldChangesTheSettledStateCacheKey) {
  const sim::SimSetup base = sim::load_sim_setup(std::string(TAUGAIT_SOURCE_DIR) + "/configs");
  const std::string key = sim::settle_key(base);
  for (int i = 0; i < field_count<sim::ServoParams>(); ++i) {
    sim::SimSetup s = base;
    NudgeOne nudge{i};
    visit_fields(nudge, s.servo);
    EXPECT_NE(sim::settle_key(s), key) << "servo field " << i;
  }
  for (int i = 0; i < field_count<sim::PhysicsParams>(); ++i) {
    sim::SimSetup s = base;
    NudgeOne nudge{i};
    visit_fields(nudge, s.physics);
    EXPECT_NE(sim::settle_key(s), key) << "physics field " << i;
  }
}

TEST(ConfigFields, AKeyOutsideTheListIsRefusedByTheLoader) {
  const fs::path p = write_file("servo_unknown.yaml", "stall_torque: 1.5\nstall_torqe: 1.6");
  EXPECT_THAT([&] { (void)sim::load_servo_params(p.string()); },
              ThrowsMessage<config::ConfigError>(HasSubstr("stall_torqe")));
}
