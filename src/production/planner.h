// The InPrep stage off the frame loop: a thread of the engine's own on which chunks are planned (speech
// synthesized, gestures planned and synchronized, the face prepared: production::plan_chunk) while earlier
// chunks are performed. The frame loop hands a job over and looks at it later; it never waits for it on the
// wall clock. On the simulated clock the engine waits for the jobs handed over in the frame before, so a run
// is the same whatever the machine's speed. The thread starts with the first job.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "production/chunk_plan.h"
#include "production/model_parts.h"
#include "production/validation.h"

namespace coverbal::production {

// One chunk to plan. The inputs are set before the job is handed over and not touched afterwards; the
// planner writes `plan` or `error`, then sets `finished` (release), and nothing after it. Shared by the
// chunk's blackboard and the planner, so a chunk retired while its job runs leaves the job alone.
struct PlanJob {
  std::shared_ptr<const ValidUtterance> utterance;
  int chunk = 0;  // index among the utterance's chunks
  VoiceOptions voice;
  std::unique_ptr<ChunkPlan> plan;
  std::string error;  // the planner failed (coverbal::Error's message)
  std::atomic<bool> finished{false};
};

// How a job is planned: production::plan_chunk of the job's chunk (tests put failures in its place).
using PlanFunction = std::function<ChunkPlan(const PlanJob& job, const Model::Parts& model)>;
ChunkPlan plan_job(const PlanJob& job, const Model::Parts& model);

class Planner {
 public:
  // The model must outlive the planner. `finished` (may be empty) is called on the planner's thread after
  // each job is finished, with no lock held.
  explicit Planner(const Model::Parts& model, std::function<void()> finished = {})
      : model_(model), plan_(plan_job), finished_(std::move(finished)) {}
  ~Planner();  // stops the thread (a job being planned is finished first)
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  void submit(std::shared_ptr<PlanJob> job);
  // Blocks until the job is finished.
  void wait(const PlanJob& job);
  // Blocks until no job is queued or being planned and the thread holds none (for tests that count memory).
  void wait_idle();
  // Replaces the plan function; only before the first job (throws coverbal::Error afterwards).
  void set_plan_function(PlanFunction plan);

 private:
  void run();

  const Model::Parts& model_;
  PlanFunction plan_;
  const std::function<void()> finished_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::deque<std::shared_ptr<PlanJob>> jobs_;
  bool busy_ = false;  // the thread holds a job
  bool stop_ = false;
};

}  // namespace coverbal::production
