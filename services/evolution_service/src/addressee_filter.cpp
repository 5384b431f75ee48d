#include <taugait/evolution_service/addressee_filter.hpp>

#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace taugait::evolution_service {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

// Reads the leading fields of an EvaluationRequest from its CDR: run_id (string), generation
// (uint32), request_id (uint64), worker_id (string). Offsets count from the end of the 4-byte
// encapsulation header, and each field is aligned to its own size.
class CdrPrefix {
 public:
  CdrPrefix(const std::uint8_t* data, std::uint32_t length) : data_(data), end_(length) {
    if (length < 4 || data[0] != 0 || (data[1] != 0 && data[1] != 1)) return;  // CDR_BE / CDR_LE only
    little_ = data[1] == 1;
    ok_ = true;
  }
  std::optional<std::uint64_t> number(std::size_t size) {
    align(size);
    if (!ok_ || 4 + at_ + size > end_) return std::nullopt;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const std::uint64_t byte = data_[4 + at_ + (little_ ? i : size - 1 - i)];
      v |= byte << (8 * i);
    }
    at_ += size;
    return v;
  }
  std::optional<std::string_view> text() {
    const auto n = number(4);
    if (!n || *n == 0 || 4 + at_ + *n > end_) return std::nullopt;  // the length counts the NUL
    const auto* chars = reinterpret_cast<const char*>(data_ + 4 + at_);
    at_ += *n;
    return std::string_view(chars, *n - 1);
  }

 private:
  void align(std::size_t size) { at_ = (at_ + size - 1) / size * size; }
  const std::uint8_t* data_;
  std::size_t end_;
  std::size_t at_ = 0;
  bool little_ = true, ok_ = false;
};

class AddresseeFilter final : public fdds::IContentFilter {
 public:
  explicit AddresseeFilter(std::string worker_id) : worker_id_(std::move(worker_id)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    return addressed_to(payload, worker_id_);
  }

 private:
  std::string worker_id_;
};

class AddresseeFilterFactory final : public fdds::IContentFilterFactory {
 public:
  ReturnCode create_content_filter(const char*, const char*, const fdds::TopicDataType*, const char*,
                                   const ParameterSeq& parameters, fdds::IContentFilter*& filter) override {
    if (parameters.length() != 1 || parameters[0] == nullptr) return ReturnCode::RETCODE_BAD_PARAMETER;
    delete static_cast<AddresseeFilter*>(filter);  // an update replaces the previous instance
    filter = new AddresseeFilter(parameters[0]);
    return ReturnCode::RETCODE_OK;
  }
  ReturnCode delete_content_filter(const char*, fdds::IContentFilter* filter) override {
    delete static_cast<AddresseeFilter*>(filter);
    return ReturnCode::RETCODE_OK;
  }
};

}  // namespace

bool addressed_to(const eprosima::fastrtps::rtps::SerializedPayload_t& payload, std::string_view worker_id) {
  CdrPrefix cdr(payload.data, payload.length);
  if (!cdr.text() || !cdr.number(4) || !cdr.number(8)) return false;  // run_id, generation, request_id
  const auto addressee = cdr.text();
  return addressee && (addressee->empty() || *addressee == worker_id);
}

void register_addressee_filter(dds::Participant& participant) {
  static AddresseeFilterFactory factory;  // outlives every participant
  if (participant.native().lookup_content_filter_factory(kAddresseeFilterClass) == nullptr)
    participant.native().register_content_filter_factory(kAddresseeFilterClass, &factory);
}

dds::ContentFilter addressee_filter(const std::string& worker_id) {
  return {kAddresseeFilterClass, "worker_id = %0", {worker_id}};
}

}  // namespace taugait::evolution_service
