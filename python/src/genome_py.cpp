// Genomes from files, and the substrate network a genome decodes into, as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>

#include <taugait/config/config_set.hpp>
#include <taugait/evolution/errors.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution/substrate.hpp>
#include <taugait/gait/joint_roles.hpp>

#include "bindings.hpp"
#include "convert.hpp"

namespace taugait::python {

namespace ev = evolution;

namespace {

// One stage of links ("input_hidden" or "hidden_output") of a decoded substrate.
const std::vector<ev::SubstrateLink>& stage_of(const ev::SubstrateSpec& s, const std::string& stage) {
  if (stage == "input_hidden") return s.input_hidden;
  if (stage == "hidden_output") return s.hidden_output;
  throw py::value_error("stage must be 'input_hidden' or 'hidden_output', not '" + stage + "'");
}

std::pair<std::uint32_t, std::uint32_t> shape_of(const ev::SubstrateSpec& s, const std::string& stage) {
  return stage == "input_hidden" ? std::pair{s.num_hidden, s.num_inputs} : std::pair{s.num_outputs, s.num_hidden};
}

// A dense (targets, sources) matrix of the stage's links: `value` of each, `absent` elsewhere.
template <class F>
py::array_t<double> dense(const ev::SubstrateSpec& s, const std::string& stage, F value, double absent) {
  const auto& links = stage_of(s, stage);
  const auto [rows, cols] = shape_of(s, stage);
  py::array_t<double> a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < rows; ++r)
    for (py::ssize_t c = 0; c < cols; ++c) m(r, c) = absent;
  for (const auto& l : links) m(l.target, l.source) = value(l);
  return a;
}

}  // namespace

void bind_genome(py::module_& m) {
  py::class_<ev::SubstrateSpec>(m, "Substrate",
                                "The substrate network a genome decodes into: inputs -> hidden -> outputs, each "
                                "expressed link with its weight and delay (control ticks).")
      .def_readonly("num_inputs", &ev::SubstrateSpec::num_inputs)
      .def_readonly("num_hidden", &ev::SubstrateSpec::num_hidden)
      .def_readonly("num_outputs", &ev::SubstrateSpec::num_outputs)
      .def_readonly("max_delay", &ev::SubstrateSpec::max_delay, "The largest delay a link may have, in ticks")
      .def(
          "links",
          [](const ev::SubstrateSpec& s, const std::string& stage) {
            const auto& links = stage_of(s, stage);
            py::array_t<std::uint32_t> source(static_cast<py::ssize_t>(links.size())),
                target(static_cast<py::ssize_t>(links.size())), delay(static_cast<py::ssize_t>(links.size()));
            py::array_t<double> weight(static_cast<py::ssize_t>(links.size()));
            auto so = source.mutable_unchecked<1>(), ta = target.mutable_unchecked<1>(),
                 de = delay.mutable_unchecked<1>();
            auto we = weight.mutable_unchecked<1>();
            for (std::size_t i = 0; i < links.size(); ++i) {
              const auto k = static_cast<py::ssize_t>(i);
              so(k) = links[i].source, ta(k) = links[i].target, we(k) = links[i].weight, de(k) = links[i].delay;
            }
            py::dict d;
            d["source"] = source;
            d["target"] = target;
            d["weight"] = weight;
            d["delay"] = delay;
            return d;
          },
          py::arg("stage"),
          "The expressed links of a stage ('input_hidden' or 'hidden_output') as numpy columns: source, target, "
          "weight, delay")
      .def(
          "weights",
          [](const ev::SubstrateSpec& s, const std::string& stage) {
            return dense(
                s, stage, [](const ev::SubstrateLink& l) { return l.weight; }, 0.0);
          },
          py::arg("stage"), "A (targets, sources) matrix of the stage's weights, 0 where no link is expressed")
      .def(
          "delays",
          [](const ev::SubstrateSpec& s, const std::string& stage) {
            return dense(
                s, stage, [](const ev::SubstrateLink& l) { return static_cast<double>(l.delay); },
                std::numeric_limits<double>::quiet_NaN());
          },
          py::arg("stage"),
          "A (targets, sources) matrix of the stage's delays in ticks, NaN where no link is expressed");

  py::class_<ev::GenomeFile>(m, "Genome", "A CPPN genome with the method it is for and what its file records.")
      .def_readonly("method", &ev::GenomeFile::method,
                    "hyperneat, tau-hyperneat, tau-zero, tau-fixed or hyperneat-leaky")
      .def_readonly("info", &ev::GenomeFile::info, "What the file records: fitness, distance, generation, ...")
      .def_property_readonly("id", [](const ev::GenomeFile& g) { return g.genome.id; })
      .def_property_readonly("nodes", [](const ev::GenomeFile& g) { return g.genome.nodes.size(); })
      .def_property_readonly("connections", [](const ev::GenomeFile& g) { return g.genome.connections.size(); })
      .def(
          "decode",
          [](const ev::GenomeFile& g, std::optional<std::filesystem::path> substrate,
             std::optional<std::string> method) {
            const std::string name = method.value_or(g.method);
            if (name.empty()) throw ev::InvalidInput("the genome names no method: give method=...");
            const std::filesystem::path layout = substrate.value_or(taugait::config::ConfigSet().substrate());
            return ev::decode(g.genome, ev::method_from_name(name), taugait::gait::load_gait_substrate(layout));
          },
          py::arg("substrate") = py::none(), py::arg("method") = py::none(),
          "The substrate network the genome decodes into, on a substrate layout file (default: the built-in "
          "configs/substrate/quadratot.yaml) with the genome's method (or `method`)")
      .def("__repr__", [](const ev::GenomeFile& g) {
        const auto f = g.info.find("fitness");
        return "<taugait.Genome " + std::to_string(g.genome.id) + " (" + g.method + ")" +
               (f == g.info.end() ? "" : ", F " + std::to_string(f->second)) + ">";
      });

  m.def(
      "load_genome", [](const std::filesystem::path& path) { return ev::load_genome(path); }, py::arg("path"),
      "Reads a genome file (a run's champion.genome.yaml); InvalidInput naming the defect");
}

}  // namespace taugait::python
