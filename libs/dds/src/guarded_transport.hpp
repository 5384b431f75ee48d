// The RtpsGuard as a Fast DDS transport: each of a secured participant's transports is wrapped in
// a ChainingTransport whose receive() asks the guard first and logs what it drops.
#pragma once

#include <memory>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <taugait/dds/rtps_guard.hpp>

namespace taugait::dds {

// Puts `guard` in front of every transport of `qos` (Fast DDS's builtin UDPv4 and shared memory
// made explicit first, when the profile uses them).
void guard_transports(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::shared_ptr<RtpsGuard>& guard);

}  // namespace taugait::dds
