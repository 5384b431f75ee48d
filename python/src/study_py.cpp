// A study's plan and runs as the C++ side reads them (strictly); its tables are read in Python.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <taugait/experiment/study.hpp>

#include "bindings.hpp"

namespace taugait::python {

namespace ex = experiment;

void bind_study(py::module_& m) {
  py::class_<ex::StudyPlan>(m, "StudyPlan", "What a study is: study.yaml")
      .def_readonly("name", &ex::StudyPlan::name)
      .def_readonly("description", &ex::StudyPlan::description)
      .def_readonly("methods", &ex::StudyPlan::methods)
      .def_readonly("runs", &ex::StudyPlan::runs, "Runs per method")
      .def_readonly("generations", &ex::StudyPlan::generations)
      .def_readonly("population", &ex::StudyPlan::population)
      .def_readonly("seed", &ex::StudyPlan::seed, "Run k's seed is seed + k - 1")
      .def_readonly("primary_endpoint", &ex::StudyPlan::primary_endpoint)
      .def_readonly("config_dir", &ex::StudyPlan::config_dir)
      .def_readonly("source_commit", &ex::StudyPlan::source_commit)
      .def_readonly("setup_fingerprint", &ex::StudyPlan::setup_fingerprint);

  py::class_<ex::StudyRun>(m, "StudyRun", "One run of a study")
      .def_readonly("method", &ex::StudyRun::method)
      .def_readonly("index", &ex::StudyRun::index, "1-based")
      .def_readonly("seed", &ex::StudyRun::seed)
      .def_readonly("dir", &ex::StudyRun::dir)
      .def_property_readonly("id", &ex::StudyRun::id, "<method>-<index>")
      .def_property_readonly(
          "finished_generations", [](const ex::StudyRun& r) { return ex::finished_generations(r.dir); },
          "Generations its newest readable checkpoint holds")
      .def("__repr__", [](const ex::StudyRun& r) { return "<taugait.StudyRun " + r.id() + ">"; });

  m.def("_read_study", &ex::read_study_file, py::arg("path"));
  m.def("_study_runs", &ex::study_runs, py::arg("plan"), py::arg("path"));
}

}  // namespace taugait::python
