#include <taugait/evolution/substrate.hpp>
#include <taugait/evolution/substrate_file.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <type_traits>

#include <taugait/config/field_reader.hpp>
#include <taugait/config/field_visitor.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/evolution/errors.hpp>

namespace taugait::evolution {

std::string method_name(Method m) {
  const auto i = static_cast<std::size_t>(m);
  return i < std::size(kMethodNames) ? kMethodNames[i] : "?";
}

Method method_from_name(const std::string& name) {
  for (std::size_t i = 0; i < std::size(kMethodNames); ++i) {
    if (name == kMethodNames[i]) return static_cast<Method>(i);
  }
  std::string known;
  for (const char* n : kMethodNames) known += (known.empty() ? "" : ", ") + std::string(n);
  throw InvalidInput("unknown method '" + name + "' (" + known + ")");
}

bool has_delays(Method m) {
  return m == Method::tau_hyperneat || m == Method::tau_fixed;
}

std::uint32_t fixed_delay(int stage, std::uint32_t source, std::uint32_t target, std::uint32_t max_ticks) {
  // SplitMix64's finaliser of the link's place: stateless, cheap (decode runs once per trial) and the
  // same on every platform.
  std::uint64_t z = (static_cast<std::uint64_t>(stage) << 42) ^ (static_cast<std::uint64_t>(source) << 21) ^ target;
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z % (static_cast<std::uint64_t>(max_ticks) + 1));
}

std::uint32_t cppn_inputs(const SubstrateLayout& layout) {
  return layout.add_distance_input ? 5 : 4;
}
std::uint32_t cppn_outputs(Method m) {
  return m == Method::hyperneat || m == Method::hyperneat_leaky ? 2 : 4;
}

namespace {

// Roles as parse_substrate_layout's contract says: what a role means is the task's (e.g. the gait's
// joint roles), that each input and output says what it carries, once, is the substrate's.
void check_roles(const SubstrateLayout& l, const std::string& origin) {
  auto check_layer = [&](const std::vector<SubstrateCell>& cells, const char* key, const char* layer) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string where = origin + ": " + key + "[" + std::to_string(i) + "]";
      if (cells[i].role.empty()) throw InvalidInput(where + ": a cell of the " + layer + " layer needs a role");
      if (!seen.insert(cells[i].role).second)
        throw InvalidInput(where + ": role '" + cells[i].role + "' appears twice in the " + layer + " layer");
    }
  };
  check_layer(l.inputs, "inputs", "input");
  for (std::size_t i = 0; i < l.hidden.size(); ++i) {
    if (!l.hidden[i].role.empty())
      throw InvalidInput(origin + ": hidden[" + std::to_string(i) + "]: a hidden cell has no role");
  }
  check_layer(l.outputs, "outputs", "output");
}

std::vector<SubstrateCell> parse_layer(const YAML::Node& n, const std::string& origin, const std::string& key) {
  if (!n || !n.IsSequence() || n.size() == 0)
    throw InvalidInput(origin + ": key '" + key + "': expected a list of cells");
  if (n.size() > kMaxLayerCells)
    throw InvalidInput(origin + ": key '" + key + "': " + std::to_string(n.size()) + " cells; at most " +
                       std::to_string(kMaxLayerCells));
  std::vector<SubstrateCell> cells;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string where = origin + ": " + key + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap() || !n[i]["x"] || !n[i]["y"]) throw InvalidInput(where + ": expected {x: .., y: .., role: ..}");
    config::FieldReader c(n[i], where);
    SubstrateCell cell;
    cell.x = c.number("x", 0, -1, 1);
    cell.y = c.number("y", 0, -1, 1);
    cell.role = c.text("role", "");
    c.finish();
    cells.push_back(cell);
  }
  return cells;
}

// SubstrateLayout's scalar fields, each listed once: the reader and format_substrate_layout visit
// this list (in the order the written file shows them). The layers are lists of cells, read by
// parse_layer and written by format_layer.
template <class Visitor, class L>
requires std::same_as<std::remove_const_t<L>, SubstrateLayout>
void visit_scalar_fields(Visitor& v, L& l) {
  v.number("weight_threshold", l.weight_threshold, 0, 0.999);
  v.number("max_weight", l.max_weight, 0, 1e3);
  v.count("max_delay_ticks", l.max_delay_ticks, 0, 1000);
  v.number("leak_ticks", l.leak_ticks, 1, 1e4);
  v.number("tick_rate", l.tick_rate, 1, 1e5);
  v.number("gait_frequency", l.gait_frequency, 0, 1e3);
  v.flag("oscillator", l.oscillator);
  v.flag("add_distance_input", l.add_distance_input);
  v.flag("squash_inputs", l.squash_inputs);
}

// A member added to SubstrateLayout must join the list above (or be a layer): its size (x86-64)
// with the fields listed.
static_assert(sizeof(SubstrateLayout) == 128, "SubstrateLayout changed: list the new field in visit_scalar_fields");

double scale_weight(double w, double threshold, double max_weight) {
  // Linear map of (threshold, 1] -> (0, max] and [-1, -threshold) -> [-max, 0).
  return w > 0 ? max_weight * (w - threshold) / (1 - threshold) : -max_weight * (-w - threshold) / (1 - threshold);
}

}  // namespace

SubstrateLayout parse_substrate_layout(const std::string& yaml, const std::string& origin) {
  SubstrateLayout l;
  try {
    config::FieldReader r(config::load_text(yaml, origin), origin);
    config::ReadFields read{r};
    visit_scalar_fields(read, l);
    l.inputs = parse_layer(r.node("inputs"), origin, "inputs");
    l.hidden = parse_layer(r.node("hidden"), origin, "hidden");
    l.outputs = parse_layer(r.node("outputs"), origin, "outputs");
    r.finish();
  } catch (const config::ConfigError& e) {
    throw InvalidInput(e.what());
  }
  check_roles(l, origin);
  return l;
}

namespace {

// The shortest text that reads back to exactly `v`.
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Writes each visited field as a `key: value` line, numbers as their shortest exact text.
struct FormatFields {
  std::ostringstream& out;
  void number(const char* key, double field, double, double) { out << key << ": " << shortest(field) << "\n"; }
  void count(const char* key, std::uint32_t field, int, int) { out << key << ": " << field << "\n"; }
  void flag(const char* key, bool field) { out << key << ": " << (field ? "true" : "false") << "\n"; }
};

void format_layer(std::ostringstream& out, const char* key, const std::vector<SubstrateCell>& cells) {
  out << key << ":\n";
  for (const SubstrateCell& c : cells) {
    out << "  - {x: " << shortest(c.x) << ", y: " << shortest(c.y);
    if (!c.role.empty()) out << ", role: " << c.role;
    out << "}\n";
  }
}

}  // namespace

std::string format_substrate_layout(const SubstrateLayout& l, const std::string& header) {
  std::ostringstream out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out << (line.empty() ? "#" : "# " + line) << "\n";
  if (!header.empty()) out << "\n";
  FormatFields format{out};
  visit_scalar_fields(format, l);
  out << "\n";
  format_layer(out, "inputs", l.inputs);
  format_layer(out, "hidden", l.hidden);
  format_layer(out, "outputs", l.outputs);
  return out.str();
}

SubstrateLayout load_substrate_layout(const std::filesystem::path& file) {
  return parse_substrate_layout(
      config::read_input_file_or_throw<InvalidInput>(file, config::kMaxConfigBytes, "substrate layout"), file.string());
}

SubstrateSpec decode(const Genome& genome, Method method, const SubstrateLayout& layout) {
  validate(genome, cppn_inputs(layout), cppn_outputs(method));
  Cppn cppn(genome);
  SubstrateSpec spec;
  spec.num_inputs = static_cast<std::uint32_t>(layout.inputs.size());
  spec.num_hidden = static_cast<std::uint32_t>(layout.hidden.size());
  spec.num_outputs = static_cast<std::uint32_t>(layout.outputs.size());
  spec.max_delay = has_delays(method) ? layout.max_delay_ticks : 0;
  if (method == Method::hyperneat_leaky) spec.leak = 1.0 / layout.leak_ticks;
  double in[5];
  double out[4];
  const std::span<double> outputs(out, cppn_outputs(method));
  auto query = [&](const std::vector<SubstrateCell>& from, const std::vector<SubstrateCell>& to, int stage,
                   std::vector<SubstrateLink>& links) {
    for (std::uint32_t j = 0; j < from.size(); ++j) {
      for (std::uint32_t k = 0; k < to.size(); ++k) {
        in[0] = from[j].x;
        in[1] = from[j].y;
        in[2] = to[k].x;
        in[3] = to[k].y;
        in[4] = std::hypot(to[k].x - from[j].x, to[k].y - from[j].y);
        cppn.evaluate(std::span<const double>(in, cppn_inputs(layout)), outputs);
        const double w = cppn_outputs(method) == 2 ? out[stage] : out[2 * static_cast<std::ptrdiff_t>(stage)];
        if (!(std::fabs(w) > layout.weight_threshold)) continue;
        SubstrateLink link{j, k, scale_weight(w, layout.weight_threshold, layout.max_weight), 0};
        if (method == Method::tau_hyperneat) {
          const double tau = std::clamp(out[2 * stage + 1], -1.0, 1.0);
          link.delay = static_cast<std::uint32_t>(std::lround(layout.max_delay_ticks / 2.0 * (tau + 1.0)));
        } else if (method == Method::tau_fixed) {
          link.delay = fixed_delay(stage, j, k, layout.max_delay_ticks);
        }
        links.push_back(link);
      }
    }
  };
  query(layout.inputs, layout.hidden, 0, spec.input_hidden);
  query(layout.hidden, layout.outputs, 1, spec.hidden_output);
  return spec;
}

}  // namespace taugait::evolution
