// The content filter that sends each evaluation request to its addressee only: it reads
// worker_id from the request's CDR in either byte order, passes requests for any worker (""),
// and refuses payloads it cannot read rather than delivering them.
#include <gtest/gtest.h>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <taugait/evolution_service/addressee_filter.hpp>
#include <taugait/msg/type_support.hpp>

namespace es = taugait::evolution_service;
namespace msg = taugait::msg;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

msg::EvaluationRequest request(const std::string& run, const std::string& worker) {
  msg::EvaluationRequest r;
  r.run_id(run);
  r.generation(7);
  r.request_id(0x0102030405060708ull);
  r.worker_id(worker);
  r.genome().connections().resize(3);
  r.setup_fingerprint("fp3 ...");
  return r;
}

// As a DataWriter serializes it (little-endian CDR on this host).
SerializedPayload_t serialized(msg::EvaluationRequest r) {
  msg::TypeSupport<msg::EvaluationRequest>::PubSubType type;
  SerializedPayload_t p(type.getSerializedSizeProvider(&r)());
  EXPECT_TRUE(type.serialize(&r, &p));
  return p;
}

// The same request in big-endian CDR, as a peer on such a host would send it.
SerializedPayload_t big_endian(msg::EvaluationRequest r) {
  SerializedPayload_t p(4096);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(p.data), p.max_size);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::BIG_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  r.serialize(cdr);
  p.length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
  return p;
}

// A deep copy (SerializedPayload_t's own copy shares the buffer).
SerializedPayload_t copy_of(const SerializedPayload_t& p) {
  SerializedPayload_t c(p.max_size);
  c.copy(&p);
  return c;
}

}  // namespace

TEST(AddresseeFilter, ARequestPassesForItsWorkerOnly) {
  // Run ids of every length modulo 8 move request_id's alignment padding.
  for (const std::string run : {"r", "run-2", "20261224T010000-tau-hyperneat-s1", "1234567"}) {
    const SerializedPayload_t p = serialized(request(run, "vm-4410"));
    EXPECT_TRUE(es::addressed_to(p, "vm-4410")) << run;
    EXPECT_FALSE(es::addressed_to(p, "vm-4411")) << run;
    EXPECT_FALSE(es::addressed_to(p, "vm-441")) << run;
    EXPECT_FALSE(es::addressed_to(p, "")) << run;
    const SerializedPayload_t b = big_endian(request(run, "vm-4410"));
    EXPECT_TRUE(es::addressed_to(b, "vm-4410")) << run;
    EXPECT_FALSE(es::addressed_to(b, "vm-4411")) << run;
  }
}

TEST(AddresseeFilter, ARequestForAnyWorkerPassesForEveryOne) {
  const SerializedPayload_t p = serialized(request("run", ""));
  EXPECT_TRUE(es::addressed_to(p, "a"));
  EXPECT_TRUE(es::addressed_to(p, "b"));
}

TEST(AddresseeFilter, APayloadItCannotReadIsRefused) {
  SerializedPayload_t p = serialized(request("run", "w"));
  for (std::uint32_t cut : {0u, 3u, 8u, 20u, 30u}) {  // truncated anywhere before worker_id ends
    SerializedPayload_t t = copy_of(p);
    t.length = cut;
    EXPECT_FALSE(es::addressed_to(t, "w")) << cut;
  }
  SerializedPayload_t pl = copy_of(p);
  pl.data[1] = 3;  // PL_CDR_LE: not how this type is written
  EXPECT_FALSE(es::addressed_to(pl, "w"));
  SerializedPayload_t huge = copy_of(p);
  huge.data[4] = 0xff, huge.data[5] = 0xff, huge.data[6] = 0xff, huge.data[7] = 0x7f;  // run_id longer than the payload
  EXPECT_FALSE(es::addressed_to(huge, "w"));
}
