// Reading and writing samples of any type known by its TypeObject (every taugait type, and any
// foreign type whose writer sends a type object), without compiled-in knowledge of the type.
// This is what lets `taugait topic echo/pub` handle every topic with one piece of code.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/TypeIdentifier.h>
#include <fastrtps/types/TypeObject.h>
#include <yaml-cpp/yaml.h>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace taugait::dds {

struct DynamicTopicType {
  std::string wire_name;
  eprosima::fastrtps::types::DynamicType_ptr type;
  eprosima::fastdds::dds::TypeSupport support;  // a DynamicPubSubType named wire_name
};

// From the type objects registered in this process (taugait's own), or nullopt.
std::optional<DynamicTopicType> dynamic_type_for(const std::string& wire_name);
// From a type identifier and object received in discovery, or nullopt if they do not build.
std::optional<DynamicTopicType> dynamic_type_from(const std::string& wire_name,
                                                  const eprosima::fastrtps::types::TypeIdentifier& identifier,
                                                  const eprosima::fastrtps::types::TypeObject& object);

// An owned DynamicData of `type`.
struct DynamicDataDeleter {
  void operator()(eprosima::fastrtps::types::DynamicData* d) const;
};
using DynamicDataPtr = std::unique_ptr<eprosima::fastrtps::types::DynamicData, DynamicDataDeleter>;
DynamicDataPtr make_data(const eprosima::fastrtps::types::DynamicType_ptr& type);

// One JSON document on one line. Doubles are printed shortest-exact (they parse back to the
// same bits); NaN and infinities as NaN / Infinity / -Infinity, as Python's json module does.
std::string to_json(eprosima::fastrtps::types::DynamicData& data,
                    const eprosima::fastrtps::types::DynamicType_ptr& type);
// One YAML block document (no leading ---). NaN and infinities as .nan / .inf / -.inf.
std::string to_yaml(eprosima::fastrtps::types::DynamicData& data,
                    const eprosima::fastrtps::types::DynamicType_ptr& type);

// Sets the fields named in `node` (a YAML or JSON mapping); fields not named keep their values.
// An unknown field, a value of the wrong kind or an array of the wrong length is a
// std::invalid_argument naming the field's path.
void from_yaml(const YAML::Node& node, eprosima::fastrtps::types::DynamicData& data,
               const eprosima::fastrtps::types::DynamicType_ptr& type);

}  // namespace taugait::dds
