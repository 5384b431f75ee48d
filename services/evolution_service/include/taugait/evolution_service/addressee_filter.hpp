// Every evaluation request names the one worker it is for (EvaluationRequest.worker_id). Without
// a filter, DDS delivers each request to every worker, which drops the others' requests: with N
// workers the service sends N copies of every genome and each worker reads N times its share
// (the fan-out that stalled the service at 16 zero-cost workers, bench_service_capacity). With
// this content filter each worker's reader asks for its own requests, and the service's writer,
// which knows the filter too, sends each request to its addressee alone.
#pragma once

#include <string>
#include <string_view>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>

namespace taugait::evolution_service {

inline constexpr const char* kAddresseeFilterClass = "TAUGAIT_ADDRESSEE";

// Registers the filter's factory with a participant: the service's (so its writer filters) and
// every worker's (so its reader can be created on the filter). Idempotent.
void register_addressee_filter(dds::Participant& participant);

// The request reader's filter of worker `worker_id` (register_addressee_filter first).
dds::ContentFilter addressee_filter(const std::string& worker_id);

// Whether a serialized EvaluationRequest (CDR, either byte order) is for `worker_id`, or for any
// worker (an empty worker_id). False for a payload too short or malformed to say.
bool addressed_to(const eprosima::fastrtps::rtps::SerializedPayload_t& payload, std::string_view worker_id);

}  // namespace taugait::evolution_service
