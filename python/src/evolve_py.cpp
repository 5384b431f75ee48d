// An evolution in this process (no DDS): the `taugait evolution --local` loop, with a Python
// callback after each generation that may stop it. Same seed, same run, bit for bit.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <chrono>
#include <optional>
#include <string>

#include <taugait/evolution/batch_evaluator.hpp>
#include <taugait/evolution/serialization.hpp>
#include <taugait/evolution_service/evolution_run.hpp>
#include <taugait/gait/gait.hpp>

#include "bindings.hpp"

namespace taugait::python {

namespace ev = evolution;
namespace es = evolution_service;

namespace {

py::dict progress_of(const es::GenerationRecord& r, std::uint32_t generations, double seconds) {
  py::dict d;
  d["generation"] = r.generation + 1;  // generations finished
  d["generations"] = generations;
  d["best_fitness"] = r.stats.best;
  d["mean_fitness"] = r.stats.mean;
  d["std_fitness"] = r.stats.stddev;
  d["best_fitness_ever"] = r.best_ever;
  d["species"] = r.stats.species;
  d["falls"] = r.falls;
  d["errors"] = r.errors;
  d["seconds"] = seconds;
  d["new_champion"] = r.new_champion.has_value();
  return d;
}

py::dict evolve(const std::string& method, std::optional<std::uint32_t> generations,
                std::optional<std::uint32_t> population, std::uint64_t seed, const std::string& out,
                const std::string& resume, const std::string& config_dir, const std::string& neat, unsigned threads,
                const std::optional<py::function>& callback) {
  es::EvolutionOptions o;
  o.method = method;
  o.generations = generations;
  o.population = population;
  o.seed = seed;
  o.out = out;
  o.resume = resume;
  o.config_dir = config_dir;
  o.neat_config = neat;
  o.local = true;
  o.threads = threads;
  o.plot = false;
  es::EvolutionRun run(o);
  const gait::GaitSetup setup = gait::load_gait_setup(ev::method_from_name(run.run().method), run.run().config_dir);
  ev::ThreadPoolEvaluator evaluator(gait::gait_evaluator(setup), threads);
  bool stopped = false;
  while (!run.finished()) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<ev::Outcome> outcomes;
    {
      py::gil_scoped_release release;
      outcomes = evaluator.evaluate(run.population().genomes());
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const es::GenerationRecord r = run.record(outcomes, seconds);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C: the checkpoint is kept
    if (callback) {
      const py::object answer = (*callback)(progress_of(r, run.run().generations, seconds));
      if (!answer.is_none() && !answer.cast<bool>()) {
        stopped = true;
        break;
      }
    }
  }
  py::dict result;
  result["dir"] = run.dir();
  result["run_id"] = run.run().run_id;
  result["method"] = run.run().method;
  result["seed"] = run.run().seed;
  result["generations_done"] = run.population().generation();
  result["generations"] = run.run().generations;
  result["stopped"] = stopped;
  result["best_fitness_ever"] = run.best_ever();
  return result;
}

}  // namespace

void bind_evolve(py::module_& m) {
  m.def("_evolve", &evolve, py::arg("method"), py::arg("generations"), py::arg("population"), py::arg("seed"),
        py::arg("out"), py::arg("resume"), py::arg("config_dir"), py::arg("neat"), py::arg("threads"),
        py::arg("callback"));
}

}  // namespace taugait::python
