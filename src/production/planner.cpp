#include "production/planner.h"

#include <exception>
#include <utility>

#include "common/error.h"

namespace coverbal::production {

ChunkPlan plan_job(const PlanJob& job, const Model::Parts& model) {
  const ValidUtterance& u = *job.utterance;
  return plan_chunk(u.segmentation.chunks[job.chunk], u.segmentation, u.by_gesture, job.voice, model);
}

void Planner::set_plan_function(PlanFunction plan) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (thread_.joinable()) throw Error("Planner: the plan function is set before the first job");
  plan_ = std::move(plan);
}

Planner::~Planner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  work_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Planner::submit(std::shared_ptr<PlanJob> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  work_.notify_all();
}

void Planner::wait(const PlanJob& job) {
  if (job.finished.load(std::memory_order_acquire)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return job.finished.load(std::memory_order_acquire); });
}

void Planner::wait_idle() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return jobs_.empty() && !busy_; });
}

void Planner::run() {
  for (;;) {
    std::shared_ptr<PlanJob> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
      if (stop_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
      busy_ = true;
    }
    try {
      job->plan = std::make_unique<ChunkPlan>(plan_(*job, model_));
    } catch (const std::exception& e) {
      job->error = e.what();
    } catch (...) {
      job->error = "planning the chunk failed (an exception that is not a std::exception)";
    }
    {
      // Under the mutex, so that a waiter cannot miss the notification between its check and its sleep.
      std::lock_guard<std::mutex> lock(mutex_);
      job->finished.store(true, std::memory_order_release);
    }
    done_.notify_all();
    if (finished_) finished_();
    // The blackboard may have let the job go already (a dropped chunk): then it ends here.
    job.reset();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      busy_ = false;
    }
    done_.notify_all();
  }
}

}  // namespace coverbal::production
