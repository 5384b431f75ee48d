// A topic type whose samples are the serialized bytes themselves (CDR with its 4-byte
// encapsulation header), registered under any type name: what a recorder reads and a player
// writes without knowing, or decoding, the type. Keyless types only (every taugait and mirrored
// type is). No type object or type information is announced for it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace taugait::dds {

using RawSample = std::vector<std::uint8_t>;

class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // `max_bytes` bounds one sample (Fast DDS sizes its buffers by it).
  explicit RawPubSubType(const std::string& type_name, std::uint32_t max_bytes = 1u << 20);
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override;
};

}  // namespace taugait::dds
