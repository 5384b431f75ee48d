// Conversions at the Python seam, in one place: YAML nodes to and from Python objects, and
// tables of fixed-size rows to 2-D numpy arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <vector>

namespace taugait::python {

namespace py = pybind11;

// A Python dict / list / bool / int / float / str as a YAML node (TypeError for anything else).
YAML::Node to_yaml(const py::handle& value);
// A YAML node as Python: mappings as dicts, sequences as lists, scalars as int, float, bool or str.
py::object from_yaml(const YAML::Node& node);

// A vector as a 1-D float64 array (a copy).
py::array_t<double> array_of(const std::vector<double>& v);

// Rows of equally many values (std::array or robot::JointValues) as a (rows, columns) float64
// array (a copy); `columns` is the rows' size, given for an empty list.
template <class Row>
py::array_t<double> matrix_of(const std::vector<Row>& rows, std::size_t columns) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(columns)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < columns; ++j) m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = rows[i][j];
  return a;
}

}  // namespace taugait::python
