#include <taugait/view/view_json.hpp>

#include <cmath>

#include <taugait/robot/robot.hpp>

namespace taugait::view {

namespace {

using nlohmann::json;

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

template <class Values>  // std::array or std::vector of double
json numbers(const Values& values) {
  json out = json::array();
  for (double v : values) out.push_back(number(v));
  return out;
}

double seconds(std::int32_t sec, std::uint32_t nanosec) {
  return sec + nanosec * 1e-9;
}

}  // namespace

json to_json(const msg::JointState& s) {
  return {{"stamp", seconds(s.stamp_sec(), s.stamp_nanosec())},
          {"seq", s.seq()},
          {"command_seq", s.command_seq()},
          {"source", s.source().to_string()},
          {"position", numbers(s.position())},
          {"velocity", numbers(s.velocity())},
          {"load", numbers(s.load())},
          {"temperature", numbers(s.temperature())},
          {"error_flags", s.error_flags()}};
}

json to_json(const msg::Odometry& o) {
  return {{"stamp", seconds(o.stamp_sec(), o.stamp_nanosec())},
          {"seq", o.seq()},
          {"sim_time", number(o.sim_time())},
          {"source", o.source().to_string()},
          {"position", numbers(o.position())},
          {"orientation", numbers(o.orientation())},
          {"torso_contact", o.torso_contact()}};
}

json to_json(const msg::JointCommand& c) {
  return {{"stamp", seconds(c.stamp_sec(), c.stamp_nanosec())},
          {"seq", c.seq()},
          {"source", c.source().to_string()},
          {"position", numbers(c.position())}};
}

json to_json(const msg::RunProgress& p) {
  return {{"generation", p.generation()},
          {"best", number(p.best_fitness())},
          {"mean", number(p.mean_fitness())},
          {"stddev", number(p.stddev_fitness())},
          {"best_ever", number(p.best_fitness_ever())},
          {"species", p.species()}};
}

json to_json(const msg::Champion& c) {
  return {{"run_id", c.run_id().to_string()},
          {"generation", c.generation()},
          {"fitness", number(c.fitness())},
          {"fitness_distance", number(c.fitness_distance())},
          {"fitness_frequency", number(c.fitness_frequency())},
          {"distance", number(c.distance())}};
}

std::string page_config(bool replay, const std::string& replay_file, const std::string& urdf_file, double max_rate_hz,
                        const std::vector<std::string>& joint_names) {
  json names = json::array();
  for (const auto& n : joint_names) names.push_back(n);
  return dump_strict({{"mode", replay ? "replay" : "live"},
                      {"replay_file", replay_file},
                      {"urdf_file", urdf_file},
                      {"joint_names", names},
                      {"max_rate_hz", max_rate_hz}});
}

std::string dump_strict(const json& value) {
  // Every number was made finite above; `replace` keeps a foreign invalid UTF-8 string
  // (a writer's name) from throwing.
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace taugait::view
