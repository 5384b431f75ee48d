// The HyperNEAT substrate: a fixed layered geometry (configs/substrate/quadratot.yaml) whose
// connection weights, and for tau-HyperNEAT delays, a CPPN paints in; and the decoder that does so.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include <taugait/evolution/cppn.hpp>

namespace taugait::evolution {

// tau_zero: tau-HyperNEAT's CPPN (weights and delays painted) with every delay forced to 0, the
// control that tells "two more CPPN outputs" from "delays".
// tau_fixed: tau-HyperNEAT's CPPN with its delay outputs ignored; each substrate link's delay is
// instead fixed by the link's place (fixed_delay below), the same in every genome and run: the
// control that tells "the substrate has delays" from "evolution chose the delays".
// hyperneat_leaky: HyperNEAT (its CPPN, no delays) on a substrate whose hidden and output nodes
// are leaky integrators with the layout's time constant (leak_ticks): memory of the recent past
// without delay lines and without a parameter for evolution to set. The control that tells
// "delays" from "any memory in the substrate".
enum class Method { hyperneat, tau_hyperneat, tau_zero, tau_fixed, hyperneat_leaky };
inline constexpr const char* kMethodNames[] = {"hyperneat", "tau-hyperneat", "tau-zero", "tau-fixed",
                                               "hyperneat-leaky"};  // by Method
static_assert(std::size(kMethodNames) == static_cast<std::size_t>(Method::hyperneat_leaky) + 1);
std::string method_name(Method m);
Method method_from_name(const std::string& name);  // InvalidInput for an unknown name, naming the known ones
// Whether the method's substrate links carry delays (tau_hyperneat, tau_fixed).
bool has_delays(Method m);

inline constexpr std::size_t kMaxLayerCells = 1024;  // per layer; a bigger grid is a typo, not a design

struct SubstrateCell {
  double x = 0, y = 0;
  // What the cell carries, in the task's words ("" for hidden): for a gait, "joint 0".."joint N-1",
  // "sin", "cos" (gait/joint_roles.hpp).
  std::string role;
};

struct SubstrateLayout {
  std::vector<SubstrateCell> inputs;   // 11 in the paper: 9 joints + sin + cos
  std::vector<SubstrateCell> hidden;   // 12
  std::vector<SubstrateCell> outputs;  // 9 joints
  // A link is expressed when |w_cppn| > threshold; expressed weights are scaled linearly so that
  // +-threshold -> 0 and +-1 -> +-max_weight (the paper's code: 0.0111 and 0.111).
  double weight_threshold = 0.0111;
  double max_weight = 0.111;
  // tau-HyperNEAT: delay ticks = round(max_delay_ticks / 2 * (tau + 1)), tau in [-1, 1]
  std::uint32_t max_delay_ticks = 10;  // 10 ticks at 160 Hz = 62.5 ms
  // hyperneat-leaky: each hidden and output node's time constant, in ticks. Each tick a node moves
  // 1/leak_ticks of the way to its new activation. 5 ticks (31 ms) is the mean of the delays
  // tau-HyperNEAT paints, uniform over 0..max_delay_ticks.
  double leak_ticks = 5.0;
  double tick_rate = 160.0;        // Hz
  double gait_frequency = 1.32;    // Hz, of the sin/cos inputs
  bool add_distance_input = true;  // CPPN input 5: |p1 - p2|
  bool squash_inputs = true;       // input nodes pass their value through the sigmoid (paper's code)
  // false: the sin/cos cells carry a constant 1 instead (a bias: with no input at all the zero
  // state is an exact equilibrium of the substrate and nothing would ever move), so any rhythm
  // must come from the output -> input recurrence and the delays (the free-rhythm experiment).
  bool oscillator = true;
};

// Parsing checks the roles as far as a substrate knows them: every input and output cell has a
// role, none twice in its layer, and no hidden cell has one. Which roles a task needs, it checks
// itself (gait::check_joint_roles).
SubstrateLayout load_substrate_layout(const std::filesystem::path& file);
SubstrateLayout parse_substrate_layout(const std::string& yaml, const std::string& origin = "(string)");

// CPPN inputs and outputs a method needs on `layout`: (x1, y1, x2, y2[, d]) -> 2 (weights
// input->hidden, hidden->output) or 4 (interleaved w01, tau01, w12, tau12; tau_zero and tau_fixed
// ignore the taus).
std::uint32_t cppn_inputs(const SubstrateLayout& layout);
std::uint32_t cppn_outputs(Method m);

struct SubstrateLink {
  std::uint32_t source = 0;  // index in the source layer
  std::uint32_t target = 0;  // index in the target layer
  double weight = 0;
  std::uint32_t delay = 0;  // ticks
};

struct SubstrateSpec {
  std::uint32_t num_inputs = 0, num_hidden = 0, num_outputs = 0;
  std::uint32_t max_delay = 0;
  // Per tick, the fraction of the way each hidden and output node moves to its new activation:
  // 1 (the default) is no leak, the node is its activation.
  double leak = 1.0;
  std::vector<SubstrateLink> input_hidden;
  std::vector<SubstrateLink> hidden_output;
};

// tau_fixed's delay of the link source -> target of a stage (0 input->hidden, 1 hidden->output):
// uniform over 0..max_ticks, from a hash (SplitMix64) of (stage, source, target), so it depends on
// the link's place only (not on the genome, the run or which links are expressed).
std::uint32_t fixed_delay(int stage, std::uint32_t source, std::uint32_t target, std::uint32_t max_ticks);

// Queries the CPPN for every input->hidden and hidden->output pair. The genome's input/output
// counts must fit the method (InvalidInput otherwise).
SubstrateSpec decode(const Genome& genome, Method method, const SubstrateLayout& layout);

}  // namespace taugait::evolution
