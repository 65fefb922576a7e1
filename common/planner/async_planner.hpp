#pragma once
// Planning off the control loop (issue "planner": planning never blocks the 10 Hz loop).
// One worker thread runs Planner::plan(); request() only hands the poses over and returns,
// and poll() returns a finished plan once. A request made while the worker is busy replaces
// any request still waiting (the latest poses win: an older plan would be stale anyway).
// Guidance keeps following its last path until poll() delivers a new one. The planner
// service wraps this class; ReplanPolicy decides when to call request().
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/pose.hpp"
#include "planner/path.hpp"
#include "planner/planner.hpp"

namespace usv::planner {

struct AsyncPlanResult {
  std::uint64_t request_id = 0;
  std::optional<PlannedPath> path;  // empty when the request could not be planned
  std::string error;                // why (PlanError's message)
};

class AsyncPlanner {
 public:
  explicit AsyncPlanner(Planner planner);
  ~AsyncPlanner();
  AsyncPlanner(const AsyncPlanner&) = delete;
  AsyncPlanner& operator=(const AsyncPlanner&) = delete;

  /// Hands a request to the worker and returns at once.
  void request(std::uint64_t request_id, const core::Pose2D& usv, const core::Pose2D& auv);
  /// The newest finished result not yet polled, if any. Never blocks on a running plan.
  std::optional<AsyncPlanResult> poll();
  /// Whether a request is waiting or being planned.
  bool busy() const;

 private:
  struct Request {
    std::uint64_t id;
    core::Pose2D usv;
    core::Pose2D auv;
  };
  void run();

  const Planner planner_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Request> pending_;
  std::optional<AsyncPlanResult> finished_;
  bool planning_ = false;
  bool stopping_ = false;
  std::thread worker_;  // last: starts after the members it uses exist
};

}  // namespace usv::planner
