// The `taugait._taugait` extension: genomes, trials, studies and evolution as Python objects.
// Errors are Python exceptions that carry the C++ message: taugait.InvalidInput (a ValueError)
// for input the library refuses, RuntimeError for anything else.
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/errors.hpp>

#include "bindings.hpp"

PYBIND11_MODULE(_taugait, m) {
  namespace py = pybind11;
  m.doc() = "taugait: Quadratot gait learning with NEAT, HyperNEAT and tau-HyperNEAT (the C++ core)";
  static py::exception<taugait::evolution::InvalidInput> invalid(m, "InvalidInput", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const taugait::BadInput& e) {  // InvalidInput, ConfigError, ModelError, McapError
      invalid(e.what());
    }
  });
  taugait::python::bind_genome(m);
  taugait::python::bind_trial(m);
  taugait::python::bind_study(m);
  taugait::python::bind_evolve(m);
}
