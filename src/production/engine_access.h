// What coverbal's own tests reach inside an Engine: failures that validation cannot foresee (the speech
// synthesizer failing on a chunk) are put in place of the planner's work.
#pragma once

#include <coverbal/engine.h>

#include "production/planner.h"

namespace coverbal {

struct EngineAccess {
  // Plans the engine's chunks with `plan` instead of production::plan_job; before the first submit.
  static void set_plan_function(Engine& engine, production::PlanFunction plan);
  // How many utterances, chunks and gestures the engine's blackboard holds (not yet retired).
  struct Entries {
    std::size_t utterances = 0, chunks = 0, gestures = 0;
  };
  static Entries entries(const Engine& engine);
  // Waits until the engine's planner thread is idle and holds no job.
  static void wait_for_planner(Engine& engine);
};

}  // namespace coverbal
