#include "planner/async_planner.hpp"

#include <utility>

namespace usv::planner {

AsyncPlanner::AsyncPlanner(Planner planner)
    : planner_(std::move(planner)), worker_([this] { run(); }) {}

AsyncPlanner::~AsyncPlanner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();  // waits for a running plan: at most the search's time budget
}

void AsyncPlanner::request(std::uint64_t request_id, const core::Pose2D& usv,
                           const core::Pose2D& auv) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Request{request_id, usv, auv};
  }
  wake_.notify_one();
}

std::optional<AsyncPlanResult> AsyncPlanner::poll() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<AsyncPlanResult> result = std::move(finished_);
  finished_.reset();
  return result;
}

bool AsyncPlanner::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return planning_ || pending_.has_value();
}

void AsyncPlanner::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
    if (stopping_) return;
    const Request request = *pending_;
    pending_.reset();
    planning_ = true;
    lock.unlock();
    AsyncPlanResult result;
    result.request_id = request.id;
    try {
      result.path = planner_.plan(request.usv, request.auv);
    } catch (const std::exception& error) {
      result.error = error.what();
    }
    lock.lock();
    planning_ = false;
    finished_ = std::move(result);
  }
}

}  // namespace usv::planner
