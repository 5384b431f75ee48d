#include <taugait/dds/raw_type.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>

namespace taugait::dds {

RawPubSubType::RawPubSubType(const std::string& type_name, std::uint32_t max_bytes) {
  setName(type_name.c_str());
  m_typeSize = max_bytes;
  m_isGetKeyDefined = false;
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool RawPubSubType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& bytes = *static_cast<RawSample*>(data);
  if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
  std::memcpy(payload->data, bytes.data(), bytes.size());
  payload->length = static_cast<std::uint32_t>(bytes.size());
  payload->encapsulation = bytes[1] & 1 ? CDR_LE : CDR_BE;  // the representation id's low byte says the byte order
  return true;
}

bool RawPubSubType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto& bytes = *static_cast<RawSample*>(data);
  bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<std::uint32_t()> RawPubSubType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->size()); };
}

void* RawPubSubType::createData() {
  return new RawSample();
}

void RawPubSubType::deleteData(void* data) {
  delete static_cast<RawSample*>(data);
}

bool RawPubSubType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;
}

}  // namespace taugait::dds
