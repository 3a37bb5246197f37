// The agents of `coverbal serve` and their frame loop (docs/serve.md): each /bml connection is one Agent,
// an Engine on the wall clock sharing the server's Model; the frame loop runs every agent's frame at the
// frame rate on one thread and pushes what the frame produced at once — the BML feedback to the agent's
// connection, the pose, face and speech to its viewers (/stream). Submitting runs elsewhere (the planning
// pool) under the agent's lock; a frame that finds an agent locked leaves it out (counted) rather than wait.
#pragma once

#include <coverbal/engine.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "serve/connection.h"
#include "serve/metrics.h"

namespace coverbal::serve {

using SteadyClock = std::chrono::steady_clock;

struct Agent {
  Agent(int id, std::string key, std::shared_ptr<const Model> model, const EngineOptions& options,
        std::shared_ptr<Connection> connection);

  const int id;
  // What a viewer must name besides the id (/stream?agent=ID:KEY): 128 random bits in hex, told only to the
  // agent's own client, so that no other client can watch it.
  const std::string key;
  bool key_matches(std::string_view given) const;
  const std::shared_ptr<Connection> connection;  // its /bml connection

  std::mutex mutex;  // guards the engine and what follows it (held while a message is submitted)
  Engine engine;
  std::map<std::string, SteadyClock::time_point> arrivals;  // block id -> when its message arrived
  int messages = 0;                                         // received, to name them

  // Its /stream connections, and whether it is gone (no viewer may join then): a lock of their own, never
  // held long, so that the network threads never wait for a submit.
  std::mutex viewers_mutex;
  std::vector<std::shared_ptr<Connection>> viewers;
  bool removed = false;
  // Adds a viewer; false once the agent is gone.
  bool add_viewer(const std::shared_ptr<Connection>& v);
};

class Hub {
 public:
  // `planned` (may be empty) is called on an agent's planning thread, with its id, each time its engine has
  // planned a chunk (EngineOptions::on_planned): a frame then lets what begins go out at once.
  Hub(std::shared_ptr<const Model> model, EngineOptions options, int max_agents, double fps, Metrics& metrics,
      std::function<void(int)> planned = {});
  ~Hub();

  // A new agent for `connection`, or null past max_agents (or once stopping).
  std::shared_ptr<Agent> add(const std::shared_ptr<Connection>& connection);
  void remove(int id);
  std::shared_ptr<Agent> find(int id) const;
  int max_agents() const { return max_agents_; }

  // Starts and stops the frame loop.
  void start();
  void stop_frames();
  // Every agent: everything interrupted by `by` and the last frame's feedback sent (the server closes the
  // connections after it, with 1001).
  void interrupt_all(const std::string& by);
  std::size_t size() const;

  // One frame of agent `a` (the caller holds a.mutex): its events sent where they go.
  void frame(Agent& a);

 private:
  void loop();

  std::shared_ptr<const Model> model_;
  EngineOptions options_;
  int max_agents_;
  double fps_;
  Metrics& metrics_;
  const std::function<void(int)> planned_;
  mutable std::mutex mutex_;
  std::map<int, std::shared_ptr<Agent>> agents_;
  int next_id_ = 1;
  int reserved_ = 0;  // agents being made (counted against max_agents_)
  bool stopping_ = false;
  std::atomic<bool> running_{false};
  std::condition_variable wake_;
  std::thread thread_;
  std::vector<std::shared_ptr<Agent>> tick_;  // the frame loop's copy of the agents (capacity reused)
};

}  // namespace coverbal::serve
