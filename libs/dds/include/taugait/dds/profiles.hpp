// Fast DDS XML profiles: the embedded configs/dds/profiles.xml plus an optional user file.
#pragma once

#include <string>
#include <vector>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <taugait/dds/options.hpp>

namespace taugait::dds {

// Loads the embedded profiles once, then `options.profiles_file` if set (each file once).
// An unreadable or malformed file is a DdsError naming the file.
void load_profiles(const DdsOptions& options);

// Names of the participant profiles loaded so far, in file order.
std::vector<std::string> participant_profile_names();

// The participant QoS of `options.profile`, with the discovery server filled in for the
// discovery-server profile. An unknown profile is a DdsError listing the known ones.
eprosima::fastdds::dds::DomainParticipantQos participant_qos(const DdsOptions& options);

// Parses "host:port" (port defaults to 11811, Fast DDS's default discovery server port).
struct ServerAddress {
  std::string host;
  std::uint16_t port = 11811;
};
ServerAddress parse_server_address(const std::string& text);

}  // namespace taugait::dds
