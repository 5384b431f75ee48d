#include <taugait/dds/dynamic_sample.hpp>

#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>
#include <variant>
#include <vector>

namespace taugait::dds {

namespace ft = eprosima::fastrtps::types;

// ---------------------------------------------------------------------------------------------
// Types

namespace {

std::optional<DynamicTopicType> wrap(const std::string& wire_name, const ft::DynamicType_ptr& type) {
  if (!type) return std::nullopt;
  DynamicTopicType t{wire_name, type, eprosima::fastdds::dds::TypeSupport(new ft::DynamicPubSubType(type))};
  t.support->setName(wire_name.c_str());  // the dynamic type may carry the IDL name instead
  return t;
}

}  // namespace

std::optional<DynamicTopicType> dynamic_type_for(const std::string& wire_name) {
  auto* factory = ft::TypeObjectFactory::get_instance();
  const ft::TypeIdentifier* id = factory->get_type_identifier(wire_name, true);
  if (!id) id = factory->get_type_identifier(wire_name, false);
  if (!id) return std::nullopt;
  const ft::TypeObject* obj = factory->get_type_object(id);
  return wrap(wire_name, factory->build_dynamic_type(wire_name, id, obj));
}

std::optional<DynamicTopicType> dynamic_type_from(const std::string& wire_name, const ft::TypeIdentifier& identifier,
                                                  const ft::TypeObject& object) {
  auto* factory = ft::TypeObjectFactory::get_instance();
  factory->add_type_object(wire_name, &identifier, &object);
  return wrap(wire_name, factory->build_dynamic_type(wire_name, &identifier, &object));
}

void DynamicDataDeleter::operator()(ft::DynamicData* d) const {
  ft::DynamicDataFactory::get_instance()->delete_data(d);
}

DynamicDataPtr make_data(const ft::DynamicType_ptr& type) {
  return DynamicDataPtr(ft::DynamicDataFactory::get_instance()->create_data(type));
}

// ---------------------------------------------------------------------------------------------
// DynamicData -> value tree -> JSON / YAML

namespace {

struct Value;
using Object = std::vector<std::pair<std::string, Value>>;
using Array = std::vector<Value>;
struct Value {
  std::variant<bool, std::int64_t, std::uint64_t, double, std::string, Array, Object> v;
};

bool is_basic(ft::TypeKind k) {
  switch (k) {
    case ft::TK_BOOLEAN:
    case ft::TK_BYTE:
    case ft::TK_INT16:
    case ft::TK_INT32:
    case ft::TK_INT64:
    case ft::TK_UINT16:
    case ft::TK_UINT32:
    case ft::TK_UINT64:
    case ft::TK_FLOAT32:
    case ft::TK_FLOAT64:
    case ft::TK_FLOAT128:
    case ft::TK_CHAR8:
    case ft::TK_STRING8:
    case ft::TK_ENUM: return true;
    default: return false;
  }
}

ft::DynamicType_ptr resolve_alias(ft::DynamicType_ptr t) {
  while (t && t->get_kind() == ft::TK_ALIAS) t = t->get_descriptor()->get_base_type();
  return t;
}

Value read_basic(ft::DynamicData& d, ft::MemberId id, ft::TypeKind kind) {
  switch (kind) {
    case ft::TK_BOOLEAN: return {d.get_bool_value(id)};
    case ft::TK_BYTE: return {std::uint64_t{d.get_byte_value(id)}};
    case ft::TK_INT16: return {std::int64_t{d.get_int16_value(id)}};
    case ft::TK_INT32: return {std::int64_t{d.get_int32_value(id)}};
    case ft::TK_INT64: return {std::int64_t{d.get_int64_value(id)}};
    case ft::TK_UINT16: return {std::uint64_t{d.get_uint16_value(id)}};
    case ft::TK_UINT32: return {std::uint64_t{d.get_uint32_value(id)}};
    case ft::TK_UINT64: return {std::uint64_t{d.get_uint64_value(id)}};
    case ft::TK_FLOAT32: return {static_cast<double>(d.get_float32_value(id))};
    case ft::TK_FLOAT64: return {d.get_float64_value(id)};
    case ft::TK_FLOAT128: return {static_cast<double>(d.get_float128_value(id))};
    case ft::TK_CHAR8: return {std::string(1, d.get_char8_value(id))};
    case ft::TK_STRING8: return {d.get_string_value(id)};
    case ft::TK_ENUM: {
      std::string s;
      d.get_enum_value(s, id);
      return {s};
    }
    default: return {std::string("<unsupported>")};
  }
}

Value read(ft::DynamicData& d, const ft::DynamicType_ptr& type_in);

Value read_element(ft::DynamicData& d, ft::MemberId id, const ft::DynamicType_ptr& type_in) {
  const ft::DynamicType_ptr type = resolve_alias(type_in);
  if (is_basic(type->get_kind())) return read_basic(d, id, type->get_kind());
  ft::DynamicData* child = d.loan_value(id);
  if (!child) return {std::string("<unreadable>")};
  Value v = read(*child, type);
  d.return_loaned_value(child);
  return v;
}

Value read(ft::DynamicData& d, const ft::DynamicType_ptr& type_in) {
  const ft::DynamicType_ptr type = resolve_alias(type_in);
  switch (type->get_kind()) {
    case ft::TK_STRUCTURE: {
      std::map<ft::MemberId, ft::DynamicTypeMember*> members;
      type->get_all_members(members);
      Object obj;
      for (const auto& [id, m] : members)
        obj.emplace_back(m->get_name(), read_element(d, id, m->get_descriptor()->get_type()));
      return {obj};
    }
    case ft::TK_ARRAY:
    case ft::TK_SEQUENCE: {
      const ft::DynamicType_ptr elem = type->get_descriptor()->get_element_type();
      const bool array = type->get_kind() == ft::TK_ARRAY;
      const std::uint32_t n = array ? type->get_total_bounds() : d.get_item_count();
      Array arr;
      arr.reserve(n);
      for (std::uint32_t i = 0; i < n; ++i) arr.push_back(read_element(d, array ? d.get_array_index({i}) : i, elem));
      return {arr};
    }
    default: return {std::string("<unsupported kind>")};
  }
}

std::string format_double(double x, bool json) {
  if (std::isnan(x)) return json ? "NaN" : ".nan";
  if (std::isinf(x)) return json ? (x > 0 ? "Infinity" : "-Infinity") : (x > 0 ? ".inf" : "-.inf");
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, end);
  // Keep doubles recognisable as such in both formats ("1" would read back as an integer).
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

void json_string(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void write_json(std::string& out, const Value& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          out += x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t>)
          out += std::to_string(x);
        else if constexpr (std::is_same_v<T, double>)
          out += format_double(x, true);
        else if constexpr (std::is_same_v<T, std::string>)
          json_string(out, x);
        else if constexpr (std::is_same_v<T, Array>) {
          out += '[';
          for (std::size_t i = 0; i < x.size(); ++i) {
            if (i) out += ", ";
            write_json(out, x[i]);
          }
          out += ']';
        } else {
          out += '{';
          for (std::size_t i = 0; i < x.size(); ++i) {
            if (i) out += ", ";
            json_string(out, x[i].first);
            out += ": ";
            write_json(out, x[i].second);
          }
          out += '}';
        }
      },
      v.v);
}

bool is_scalar(const Value& v) {
  return !std::holds_alternative<Array>(v.v) && !std::holds_alternative<Object>(v.v);
}

void write_yaml(YAML::Emitter& e, const Value& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          e << (x ? "true" : "false");
        else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::uint64_t>)
          e << std::to_string(x);
        else if constexpr (std::is_same_v<T, double>)
          e << format_double(x, false);
        else if constexpr (std::is_same_v<T, std::string>)
          e << YAML::DoubleQuoted << x;
        else if constexpr (std::is_same_v<T, Array>) {
          const bool flat = std::all_of(x.begin(), x.end(), [](const Value& i) { return is_scalar(i); });
          if (flat) e << YAML::Flow;
          e << YAML::BeginSeq;
          for (const auto& i : x) write_yaml(e, i);
          e << YAML::EndSeq;
        } else {
          e << YAML::BeginMap;
          for (const auto& [k, val] : x) {
            e << YAML::Key << k << YAML::Value;
            write_yaml(e, val);
          }
          e << YAML::EndMap;
        }
      },
      v.v);
}

}  // namespace

std::string to_json(ft::DynamicData& data, const ft::DynamicType_ptr& type) {
  std::string out;
  write_json(out, read(data, type));
  return out;
}

std::string to_yaml(ft::DynamicData& data, const ft::DynamicType_ptr& type) {
  YAML::Emitter e;
  write_yaml(e, read(data, type));
  return e.c_str();
}

// ---------------------------------------------------------------------------------------------
// YAML -> DynamicData

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument("field '" + path + "': " + what);
}

template <class T>
T scalar(const YAML::Node& n, const std::string& path, const char* expected) {
  if (!n.IsScalar()) fail(path, std::string("expected ") + expected);
  if constexpr (std::is_floating_point_v<T>) {
    const std::string& s = n.Scalar();
    if (s == "nan" || s == "NaN") return std::numeric_limits<T>::quiet_NaN();
    if (s == "inf" || s == "Infinity") return std::numeric_limits<T>::infinity();
    if (s == "-inf" || s == "-Infinity") return -std::numeric_limits<T>::infinity();
  }
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(path, std::string("expected ") + expected + ", got '" + n.Scalar() + "'");
  }
}

template <class T>
T integer(const YAML::Node& n, const std::string& path, const char* expected) {
  // yaml-cpp converts through a stream, which wraps out-of-range values; check explicitly.
  const auto wide = scalar<long double>(n, path, expected);
  if (wide != std::floor(wide) || wide < static_cast<long double>(std::numeric_limits<T>::min()) ||
      wide > static_cast<long double>(std::numeric_limits<T>::max())) {
    fail(path, std::string("expected ") + expected + ", got '" + n.Scalar() + "'");
  }
  return scalar<T>(n, path, expected);
}

void set_basic(ft::DynamicData& d, ft::MemberId id, ft::TypeKind kind, const YAML::Node& n, const std::string& path) {
  using RC = ft::ReturnCode_t;
  RC rc = RC::RETCODE_OK;
  switch (kind) {
    case ft::TK_BOOLEAN: rc = d.set_bool_value(scalar<bool>(n, path, "true or false"), id); break;
    case ft::TK_BYTE:
      rc = d.set_byte_value(static_cast<ft::octet>(integer<std::uint8_t>(n, path, "an integer 0..255")), id);
      break;
    case ft::TK_INT16: rc = d.set_int16_value(integer<std::int16_t>(n, path, "a 16-bit integer"), id); break;
    case ft::TK_INT32: rc = d.set_int32_value(integer<std::int32_t>(n, path, "a 32-bit integer"), id); break;
    case ft::TK_INT64: rc = d.set_int64_value(integer<std::int64_t>(n, path, "a 64-bit integer"), id); break;
    case ft::TK_UINT16:
      rc = d.set_uint16_value(integer<std::uint16_t>(n, path, "an unsigned 16-bit integer"), id);
      break;
    case ft::TK_UINT32:
      rc = d.set_uint32_value(integer<std::uint32_t>(n, path, "an unsigned 32-bit integer"), id);
      break;
    case ft::TK_UINT64:
      rc = d.set_uint64_value(integer<std::uint64_t>(n, path, "an unsigned 64-bit integer"), id);
      break;
    case ft::TK_FLOAT32: rc = d.set_float32_value(scalar<float>(n, path, "a number"), id); break;
    case ft::TK_FLOAT64: rc = d.set_float64_value(scalar<double>(n, path, "a number"), id); break;
    case ft::TK_FLOAT128: rc = d.set_float128_value(scalar<long double>(n, path, "a number"), id); break;
    case ft::TK_CHAR8: {
      const std::string s = scalar<std::string>(n, path, "one character");
      if (s.size() != 1) fail(path, "expected one character");
      rc = d.set_char8_value(s[0], id);
      break;
    }
    case ft::TK_STRING8: rc = d.set_string_value(scalar<std::string>(n, path, "a string"), id); break;
    case ft::TK_ENUM: rc = d.set_enum_value(scalar<std::string>(n, path, "an enumerator name"), id); break;
    default: fail(path, "this field's type cannot be set");
  }
  if (rc != RC::RETCODE_OK) fail(path, "value '" + n.Scalar() + "' does not fit (too long or out of range?)");
}

void fill(const YAML::Node& node, ft::DynamicData& d, const ft::DynamicType_ptr& type_in, const std::string& path);

void fill_element(const YAML::Node& n, ft::DynamicData& d, ft::MemberId id, const ft::DynamicType_ptr& type_in,
                  const std::string& path) {
  const ft::DynamicType_ptr type = resolve_alias(type_in);
  if (is_basic(type->get_kind())) return set_basic(d, id, type->get_kind(), n, path);
  ft::DynamicData* child = d.loan_value(id);
  if (!child) fail(path, "cannot be written");
  try {
    fill(n, *child, type, path);
  } catch (...) {
    d.return_loaned_value(child);
    throw;
  }
  d.return_loaned_value(child);
}

void fill(const YAML::Node& node, ft::DynamicData& d, const ft::DynamicType_ptr& type_in, const std::string& path) {
  const ft::DynamicType_ptr type = resolve_alias(type_in);
  const std::string where = path.empty() ? "" : path + ".";
  switch (type->get_kind()) {
    case ft::TK_STRUCTURE: {
      if (!node.IsMap()) fail(path.empty() ? "(sample)" : path, "expected a mapping of field names to values");
      std::map<std::string, ft::DynamicTypeMember*> by_name;
      type->get_all_members_by_name(by_name);
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) fail(path.empty() ? "(sample)" : path, "a key is not a field name");
        const std::string key = kv.first.Scalar();
        auto it = by_name.find(key);
        if (it == by_name.end()) {
          std::string known;
          std::map<ft::MemberId, ft::DynamicTypeMember*> ordered;
          type->get_all_members(ordered);
          for (const auto& [id, m] : ordered) known += (known.empty() ? "" : ", ") + m->get_name();
          fail(where + key, "no such field in " + type->get_name() + " (fields: " + known + ")");
        }
        fill_element(kv.second, d, it->second->get_id(), it->second->get_descriptor()->get_type(), where + key);
      }
      return;
    }
    case ft::TK_ARRAY: {
      const std::uint32_t n = type->get_total_bounds();
      if (!node.IsSequence() || node.size() != n) {
        fail(path, "expected a list of " + std::to_string(n) + " values" +
                       (node.IsSequence() ? ", got " + std::to_string(node.size()) : std::string()));
      }
      const auto elem = type->get_descriptor()->get_element_type();
      for (std::uint32_t i = 0; i < n; ++i) {
        fill_element(node[i], d, d.get_array_index({i}), elem, path + "[" + std::to_string(i) + "]");
      }
      return;
    }
    case ft::TK_SEQUENCE: {
      if (!node.IsSequence()) fail(path, "expected a list");
      const std::uint32_t bound = type->get_bounds(0);
      if (bound != 0 && node.size() > bound) {
        fail(path, "at most " + std::to_string(bound) + " elements, got " + std::to_string(node.size()));
      }
      d.clear_data();
      const auto elem = type->get_descriptor()->get_element_type();
      for (std::size_t i = 0; i < node.size(); ++i) {
        ft::MemberId id = MEMBER_ID_INVALID;
        if (d.insert_sequence_data(id) != ft::ReturnCode_t::RETCODE_OK) fail(path, "cannot grow the sequence");
        fill_element(node[i], d, id, elem, path + "[" + std::to_string(i) + "]");
      }
      return;
    }
    default: fail(path, "this field's type cannot be set");
  }
}

}  // namespace

void from_yaml(const YAML::Node& node, ft::DynamicData& data, const ft::DynamicType_ptr& type) {
  fill(node, data, type, "");
}

}  // namespace taugait::dds
