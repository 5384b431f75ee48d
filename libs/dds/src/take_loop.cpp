#include <taugait/dds/take_loop.hpp>

#include <taugait/dds/shutdown.hpp>

namespace taugait::dds {

namespace fdds = eprosima::fastdds::dds;

TakeLoop::TakeLoop() {
  waitset_.attach_condition(stop_guard_);
  if (auto* s = Shutdown::instance()) shutdown_handle_ = s->on_request([this] { stop(); });
}

TakeLoop::~TakeLoop() {
  if (auto* s = Shutdown::instance(); s && shutdown_handle_) s->remove(shutdown_handle_);
  for (auto& e : entries_) waitset_.detach_condition(e.reader->data_condition());
  waitset_.detach_condition(stop_guard_);
}

void TakeLoop::add(ReaderEndpoint& reader, std::function<void()> drain) {
  entries_.push_back({&reader, std::move(drain)});
  waitset_.attach_condition(reader.data_condition());
}

bool TakeLoop::run_once(std::chrono::nanoseconds timeout) {
  if (stopped_) return false;
  fdds::ConditionSeq active;
  const auto secs = std::chrono::duration_cast<std::chrono::seconds>(timeout);
  const eprosima::fastrtps::Duration_t wait(static_cast<std::int32_t>(secs.count()),
                                            static_cast<std::uint32_t>((timeout - secs).count()));
  waitset_.wait(active, wait);
  if (stopped_) return false;
  // A wait may report conditions no longer triggered and miss none that are: drain every reader
  // whose status says data is there (docs/dds.md 3).
  for (auto& e : entries_) {
    if (e.reader->data_condition().get_trigger_value()) e.drain();
  }
  return !stopped_;
}

void TakeLoop::run(std::chrono::milliseconds tick, const std::function<void()>& idle) {
  while (run_once(tick)) {
    if (idle) idle();
  }
}

void TakeLoop::stop() {
  stopped_ = true;
  stop_guard_.set_trigger_value(true);
}

}  // namespace taugait::dds
