#include <taugait/dds/participant.hpp>

#include <spdlog/spdlog.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>

#include "guarded_transport.hpp"

#include <taugait/dds/profiles.hpp>
#include <taugait/dds/security_check.hpp>
#include <taugait/dds/shm_cleanup.hpp>
#include <taugait/msg/type_support.hpp>

namespace taugait::dds {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

Participant::Participant(const DdsOptions& options, fdds::DomainParticipantListener* listener) : options_(options) {
  msg::register_type_objects();
  remove_stale_shm_files_once();
  fdds::DomainParticipantQos qos = participant_qos(options_);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // Discovery callbacks are not status-driven; the mask only governs entity statuses, which the
  // endpoints' own listeners handle. A secured participant's datagrams pass its guard first, and
  // its discovery callbacks its AuthenticationLog, which feeds the guard and passes them on.
  if (options_.security_dir) {
    guard_ = std::make_shared<RtpsGuard>();
    guard_transports(qos, guard_);
    authentication_ = std::make_unique<AuthenticationLog>(listener, guard_);
    listener = authentication_.get();
  }
  participant_ = factory->create_participant(options_.domain, qos, listener, fdds::StatusMask::none());
  if (!participant_) {
    throw DdsError("cannot create a DDS participant with profile '" + options_.profile + "' on domain " +
                   std::to_string(options_.domain) + " (see the Fast DDS log above)");
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create the publisher/subscriber of participant '" + options_.participant_name + "'");
  }
  spdlog::debug("DDS participant '{}' up: profile {}, domain {}", options_.participant_name, options_.profile,
                options_.domain);
  // Once per process: whether this runs secured, as whom, under which governance.
  static std::once_flag said;
  std::call_once(said, [&] {
    if (options_.security_dir) {
      const std::string role = options_.security_role.empty() ? "monitor" : options_.security_role;
      spdlog::info("DDS Security on: identity '{}' ({}), governance and permissions from {}", role,
                   (role_directory(*options_.security_dir, role) / (role + ".cert.pem")).string(),
                   role_directory(*options_.security_dir, role).string());
    } else {
      spdlog::info("DDS Security off: anyone on domain {} can read and write every topic (--security-dir turns it on)",
                   options_.domain);
    }
  });
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic& Participant::topic(std::string_view name, const fdds::TypeSupport& type) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second->get_type_name() != type.get_type_name()) {
      throw DdsError("topic '" + std::string(name) + "' already has type " + it->second->get_type_name() + ", not " +
                     type.get_type_name());
    }
    return *it->second;
  }
  if (participant_->find_type(type.get_type_name()).empty()) {
    // The type object stays on (taugait's tools build readers from it); the XTypes 1.3 type
    // information is the per-process choice of DdsOptions::type_information.
    type->auto_fill_type_information(options_.type_information);
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("cannot register type " + type.get_type_name());
    }
  }
  fdds::Topic* t = participant_->create_topic(std::string(name), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic '" + std::string(name) + "'");
  topics_.emplace(std::string(name), t);
  return *t;
}

fdds::DataWriterQos Participant::writer_qos(msg::QosRole role) {
  fdds::DataWriterQos qos;
  const std::string name = std::string(msg::role_name(role)) + "_writer";
  if (publisher_->get_datawriter_qos_from_profile(name, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("data writer profile '" + name + "' is missing from the DDS profiles");
  }
  return qos;
}

fdds::DataReaderQos Participant::reader_qos(msg::QosRole role) {
  fdds::DataReaderQos qos;
  const std::string name = std::string(msg::role_name(role)) + "_reader";
  if (subscriber_->get_datareader_qos_from_profile(name, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError("data reader profile '" + name + "' is missing from the DDS profiles");
  }
  return qos;
}

}  // namespace taugait::dds
