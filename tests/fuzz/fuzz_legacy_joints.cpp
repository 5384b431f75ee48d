// Fuzz target: the upgrade of nine-array joint messages (robot_dds/legacy_joint_messages.hpp) on
// arbitrary bytes, as a crafted recording would hold them. The first byte picks the type (even:
// JointCommand, odd: JointState). Whatever the upgrade lets through must decode as today's type
// with the nine joints of the old form in every per-joint sequence.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <taugait/msg/type_support.hpp>
#include <taugait/robot_dds/conversions.hpp>
#include <taugait/robot_dds/legacy_joint_messages.hpp>

namespace {

template <class T>
T decode_or_abort(const std::vector<std::uint8_t>& bytes) {
  typename taugait::msg::TypeSupport<T>::PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T out;
  if (!type.deserialize(&payload, &out)) std::abort();
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool state = data[0] % 2 == 1;
  const std::vector<std::uint8_t> message(data + 1, data + size);
  const auto up = taugait::robot_dds::upgrade_nine_array_message(
      state ? "taugait/msg/JointState" : "taugait/msg/JointCommand", message);
  if (!up) return 0;
  if (state) {
    const auto s = decode_or_abort<taugait::msg::JointState>(*up);
    if (!taugait::robot_dds::check_joint_state(s, taugait::robot::kQuadratotJoints).state) std::abort();
  } else {
    const auto c = decode_or_abort<taugait::msg::JointCommand>(*up);
    if (c.position().size() != 9 || (c.has_speed() && c.speed().size() != 9)) std::abort();
  }
  return 0;
}
