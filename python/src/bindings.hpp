// The parts of the `taugait` Python module, each registered by its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace taugait::python {

namespace py = pybind11;

void bind_genome(py::module_& m);  // Genome, load_genome, Substrate
void bind_trial(py::module_& m);   // Trial, TrialResult, config
void bind_study(py::module_& m);   // Study's C++ half: plan and runs
void bind_evolve(py::module_& m);  // evolve

}  // namespace taugait::python
