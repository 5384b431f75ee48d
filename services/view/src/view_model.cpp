#include <taugait/view/view_model.hpp>

#include <taugait/view/view_json.hpp>

namespace taugait::view {

void ViewModel::set_joint_state(const msg::JointState& s) {
  replace(joint_state_, s, state_version_);
}

void ViewModel::set_odometry(const msg::Odometry& o) {
  replace(odometry_, o, state_version_);
}

void ViewModel::set_command(const msg::JointCommand& c) {
  replace(command_, c, state_version_);
}

void ViewModel::add_progress(const msg::RunProgress& p) {
  {
    std::lock_guard lock(mutex_);
    if (!history_.empty() && history_.back().run_id() != p.run_id()) history_.clear();
    // A latched sample seen again (a reconnect) or a repeated generation replaces its point.
    while (!history_.empty() && history_.back().generation() >= p.generation()) history_.pop_back();
    history_.push_back(p);
    if (history_.size() > kMaxHistory) history_.erase(history_.begin());
    ++progress_version_;
  }
  changed_.notify_all();
}

void ViewModel::set_champion(const msg::Champion& c) {
  replace(champion_, c, champion_version_);
}

std::vector<StreamEvent> ViewModel::next(StreamCursor& cursor, std::chrono::milliseconds timeout) {
  // Copies under the lock; the JSON is built outside it, and only for what a page asks for.
  std::optional<msg::JointState> js;
  std::optional<msg::Odometry> odom;
  std::optional<msg::JointCommand> cmd;
  std::vector<msg::RunProgress> history;
  std::optional<msg::Champion> champion;
  bool send_state = false, send_progress = false, send_champion = false;
  {
    std::unique_lock lock(mutex_);
    auto newer = [&] {
      return stopped_ || state_version_ > cursor.state || progress_version_ > cursor.progress ||
             champion_version_ > cursor.champion;
    };
    if (!changed_.wait_for(lock, timeout, newer) || stopped_) return {};
    if (state_version_ > cursor.state) {
      send_state = true;
      js = joint_state_, odom = odometry_, cmd = command_;
      cursor.state = state_version_;
    }
    if (progress_version_ > cursor.progress) {
      send_progress = true;
      history = history_;
      cursor.progress = progress_version_;
    }
    if (champion_version_ > cursor.champion) {
      send_champion = true;
      champion = champion_;
      cursor.champion = champion_version_;
    }
  }
  std::vector<StreamEvent> events;
  using nlohmann::json;
  if (send_state) {
    json state = {{"joint_state", js ? to_json(*js) : json(nullptr)},
                  {"odometry", odom ? to_json(*odom) : json(nullptr)},
                  {"command", cmd ? to_json(*cmd) : json(nullptr)}};
    events.push_back({"state", dump_strict(state)});
  }
  if (send_progress && !history.empty()) {
    const msg::RunProgress& last = history.back();
    json points = json::array();
    for (const auto& p : history) points.push_back(to_json(p));
    json progress = {{"run_id", last.run_id().to_string()},
                     {"method", last.method().to_string()},
                     {"generations", last.generations()},
                     {"history", std::move(points)}};
    events.push_back({"progress", dump_strict(progress)});
  }
  if (send_champion && champion) events.push_back({"champion", dump_strict(to_json(*champion))});
  return events;
}

void ViewModel::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  changed_.notify_all();
}

bool ViewModel::stopped() const {
  std::lock_guard lock(mutex_);
  return stopped_;
}

std::uint64_t ViewModel::state_updates() const {
  std::lock_guard lock(mutex_);
  return state_version_;
}

}  // namespace taugait::view
