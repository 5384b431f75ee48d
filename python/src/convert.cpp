#include "convert.hpp"

#include <charconv>
#include <string>

namespace taugait::python {

YAML::Node to_yaml(const py::handle& value) {
  if (py::isinstance<py::dict>(value)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) n[py::str(k).cast<std::string>()] = to_yaml(v);
    return n;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& v : value) n.push_back(to_yaml(v));
    return n;
  }
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>());
  if (py::isinstance<py::int_>(value)) return YAML::Node(value.cast<long long>());
  if (py::isinstance<py::float_>(value)) {
    // Shortest text that reads back to the same double, so an override is exactly the value given.
    const double d = value.cast<double>();
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
    return YAML::Node(std::string(buf, end));
  }
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  throw py::type_error("a config value must be a dict, list, bool, int, float or str, not " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

py::object from_yaml(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[py::str(kv.first.Scalar())] = from_yaml(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& v : node) l.append(from_yaml(v));
      return l;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      long long i = 0;
      if (auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
          ec == std::errc() && end == s.data() + s.size())
        return py::int_(i);
      double d = 0;
      if (auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), d);
          ec == std::errc() && end == s.data() + s.size())
        return py::float_(d);
      if (s == "true" || s == "True") return py::bool_(true);
      if (s == "false" || s == "False") return py::bool_(false);
      return py::str(s);
    }
    default: return py::none();
  }
}

py::array_t<double> array_of(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) m(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}

}  // namespace taugait::python
