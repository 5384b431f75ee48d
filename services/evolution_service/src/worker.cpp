#include <taugait/evolution_service/worker.hpp>

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <taugait/controller/controller_core.hpp>
#include <taugait/controller/dds_robot.hpp>
#include <taugait/controller/dds_trial.hpp>
#include <taugait/dds/endpoint.hpp>
#include <taugait/dds/participant.hpp>
#include <taugait/dds/take_loop.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution_service/addressee_filter.hpp>
#include <taugait/gait/evaluation_msg.hpp>
#include <taugait/gait/gait.hpp>
#include <taugait/gait/genome_msg.hpp>
#include <taugait/gait/setup_fingerprint.hpp>
#include <taugait/robot_dds/conversions.hpp>

namespace taugait::evolution_service {

namespace {

std::string default_id() {
  char host[64] = {};
  gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(getpid());
}

// The set-ups of the methods asked for, each loaded once, and the fingerprint of their configs.
struct WorkerSetups {
  std::string config_dir;
  std::map<std::string, gait::GaitSetup> by_method;
  // Announced, so that a service with other configs sends nothing; configs that cannot be read
  // are announced unchecked ("") and every request then fails, naming the file.
  std::optional<std::string> fingerprint;

  const gait::GaitSetup& of(const std::string& method) {
    auto it = by_method.find(method);
    if (it == by_method.end())
      it = by_method.emplace(method, gait::load_gait_setup(evolution::method_from_name(method), config_dir)).first;
    return it->second;
  }
};

// The request's trial, run as asked once the request is checked against this worker's configs;
// an exception names what is wrong with it.
sim::TrialResult run_requested_trial(const msg::EvaluationRequest& req, WorkerSetups& setups,
                                     controller::DdsRobot* dds_robot) {
  gait::GaitSetup setup = setups.of(req.genome().method().to_string());
  // The request's trial must be one this worker can run as asked: a duration the trial
  // config would accept, at the substrate's own tick rate (a forged 1e9 s would take the
  // worker out for good; a rate of 0 or NaN would divide by it).
  if (!std::isfinite(req.trial_duration()) || req.trial_duration() < 0.01 || req.trial_duration() > 3600) {
    throw std::invalid_argument("trial_duration " + std::to_string(req.trial_duration()) +
                                " s is outside 0.01..3600 s");
  }
  // The same problem as the service's, or no score at all (a fitness for other configs would
  // be taken for this run's).
  if (const std::string theirs = req.setup_fingerprint().to_string(); !theirs.empty()) {
    if (!setups.fingerprint) setups.fingerprint = gait::setup_fingerprint(setups.config_dir);  // throws if unreadable
    if (const std::string differ = gait::fingerprint_difference(*setups.fingerprint, theirs); !differ.empty()) {
      throw std::invalid_argument("this worker's configs (" +
                                  (setups.config_dir.empty() ? std::string("built-in") : setups.config_dir) +
                                  ") differ from the service's: " + differ);
    }
  }
  if (req.control_rate() != setup.layout.tick_rate) {
    throw std::invalid_argument("control_rate " + std::to_string(req.control_rate()) +
                                " Hz differs from the substrate's tick rate " + std::to_string(setup.layout.tick_rate) +
                                " Hz");
  }
  setup.sim.trial.duration = req.trial_duration();
  setup.sim.trial.control_rate = req.control_rate();
  if (dds_robot) {
    dds_robot->expect_robot(setup.sim.model.joint_names());
    controller::ControllerCore core(setup);
    core.offer(gait::from_msg(req.genome()), setup.method);
    return controller::run_lockstep_trial(*dds_robot, core, setup.sim.trial);
  }
  return gait::run_gait_trial(gait::from_msg(req.genome()), setup);
}

}  // namespace

int run_worker(const dds::DdsOptions& dds_in, const WorkerOptions& o) {
  const std::string id = o.id.empty() ? default_id() : o.id;
  const dds::DdsOptions dds_options = dds::for_component(dds_in, "taugait worker " + id, "worker");
  dds::Participant participant(dds_options);
  dds::Writer<msg::WorkerStatus> status(participant, msg::kWorkerStatusTopic);
  register_addressee_filter(participant);
  dds::ReaderOptions own_requests;
  own_requests.content_filter = addressee_filter(id);
  dds::Reader<msg::EvaluationRequest> requests(participant, msg::kEvaluationRequestTopic, own_requests);
  dds::Writer<msg::EvaluationResult> results(participant, msg::kEvaluationResultTopic);
  std::optional<controller::DdsRobot> dds_robot;
  if (o.loop_dds) {
    dds_robot.emplace(participant, id, sim::load_sim_setup(o.config_dir).model.joint_names(), dds::ReaderOptions{},
                      controller::Loop::lockstep);
    if (!dds_robot->connect(std::chrono::seconds(30), std::chrono::seconds(30)) || !dds_robot->has_odometry()) {
      spdlog::error("--loop dds: no `taugait sim --clock lockstep` answered within 30 s");
      return 1;
    }
  }
  WorkerSetups setups;
  setups.config_dir = o.config_dir;
  try {
    setups.fingerprint = gait::setup_fingerprint(o.config_dir);
  } catch (const std::exception& e) {
    spdlog::warn("this worker's configs cannot be read ({}): every request will fail", e.what());
  }
  std::uint64_t completed = 0, refused = 0;  // refused: requests whose genome or set-up was unusable
  char host[64] = {};
  gethostname(host, sizeof host - 1);

  // Announced only once a service's reader is matched: a result written before that is lost.
  auto announce = [&] {
    if (results.counters().matched.load() == 0) return;
    msg::WorkerStatus s;
    s.worker_id(id);
    s.host(host);
    s.capacity(1);
    s.completed(completed);
    s.setup_fingerprint(setups.fingerprint.value_or(""));
    robot_dds::stamp_now(s.stamp_sec(), s.stamp_nanosec());
    status.write(s);
  };
  announce();
  spdlog::info("worker {} ready", id);

  dds::TakeLoop loop;
  auto last_announce = std::chrono::steady_clock::now();
  loop.add(requests, [&] {
    msg::EvaluationRequest req;
    while (requests.take(req)) {
      if (req.worker_id().size() != 0 && req.worker_id().to_string() != id) continue;  // someone else's
      const auto t0 = std::chrono::steady_clock::now();
      msg::EvaluationResult r = gait::reply_to(req, id);
      try {
        gait::put_score(r, gait::score_of(run_requested_trial(req, setups, dds_robot ? &*dds_robot : nullptr)));
      } catch (const std::exception& e) {
        ++refused;
        r.error(std::string(e.what()).substr(0, 255));
        spdlog::warn("request {} (genome {}): {}", req.request_id(), req.genome().id(), e.what());
      }
      r.wall_time(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      ++completed;
      results.write(r);
      // After every trial, not once the queue is empty: a worker holding requests of several
      // runs works through all of them first, and the services whose requests wait would take
      // its silence for a lost worker and send their work elsewhere as well.
      announce();
      if (o.max_requests && completed >= o.max_requests) loop.stop();
    }
    announce();
    last_announce = std::chrono::steady_clock::now();
  });
  loop.run(std::chrono::milliseconds(100), [&] {
    if (std::chrono::steady_clock::now() - last_announce > std::chrono::milliseconds(500)) {
      announce();
      last_announce = std::chrono::steady_clock::now();
    }
  });
  spdlog::info("worker {} down after {} evaluations ({} refused as malformed)", id, completed, refused);
  return 0;
}

}  // namespace taugait::evolution_service
