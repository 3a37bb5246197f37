#include "serve/agents.h"

#include <algorithm>
#include <cstdio>
#include <random>

#include "serve/stream.h"

namespace coverbal::serve {

namespace {

// 128 bits from the system's random source, in hex.
std::string random_key() {
  std::random_device source;
  std::string key;
  for (int k = 0; k < 4; ++k) {
    char word[9];
    std::snprintf(word, sizeof word, "%08x", static_cast<unsigned>(source()));
    key += word;
  }
  return key;
}

EngineOptions on_wall_clock(EngineOptions o) {
  o.clock = Clock::kWall;
  o.record_timeline = false;  // a live agent stays the same size however long it runs
  return o;
}

// "bml1" of "bml1:start" (or of "bml1:end") when the element is that blockProgress.
bool is_block_progress(const Event& e, std::string_view which, std::string& block) {
  const std::string_view id = e.bml_id;
  if (!e.text.starts_with("<blockProgress") || id.size() <= which.size() + 1 || !id.ends_with(which) ||
      id[id.size() - which.size() - 1] != ':')
    return false;
  block.assign(id.substr(0, id.size() - which.size() - 1));
  return true;
}

}  // namespace

Agent::Agent(int agent_id, std::string agent_key, std::shared_ptr<const Model> model,
             const EngineOptions& options, std::shared_ptr<Connection> c)
    : id(agent_id),
      key(std::move(agent_key)),
      connection(std::move(c)),
      engine(std::move(model), on_wall_clock(options)) {}

bool Agent::key_matches(std::string_view given) const {
  // In time independent of where they differ.
  if (given.size() != key.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < key.size(); ++i)
    diff |= static_cast<unsigned char>(given[i]) ^ static_cast<unsigned char>(key[i]);
  return diff == 0;
}

bool Agent::add_viewer(const std::shared_ptr<Connection>& v) {
  std::lock_guard lock(viewers_mutex);
  if (removed) return false;
  viewers.push_back(v);
  return true;
}

Hub::Hub(std::shared_ptr<const Model> model, EngineOptions options, int max_agents, double fps,
         Metrics& metrics, std::function<void(int)> planned)
    : model_(std::move(model)),
      options_(std::move(options)),
      max_agents_(max_agents),
      fps_(fps),
      metrics_(metrics),
      planned_(std::move(planned)) {}

Hub::~Hub() { stop_frames(); }

std::shared_ptr<Agent> Hub::add(const std::shared_ptr<Connection>& connection) {
  int id = 0;
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || static_cast<int>(agents_.size()) + reserved_ >= max_agents_) return nullptr;
    id = next_id_++;
    ++reserved_;
  }
  // Made outside the lock, which the frame loop takes every tick.
  EngineOptions options = options_;
  if (planned_) options.on_planned = [planned = planned_, id] { planned(id); };
  auto a = std::make_shared<Agent>(id, random_key(), model_, options, connection);
  std::lock_guard lock(mutex_);
  --reserved_;
  if (stopping_) return nullptr;
  agents_.emplace(a->id, a);
  metrics_.agents.store(static_cast<std::int64_t>(agents_.size()), std::memory_order_relaxed);
  metrics_.agents_total.fetch_add(1, std::memory_order_relaxed);
  return a;
}

void Hub::remove(int id) {
  std::shared_ptr<Agent> gone;  // destroyed outside the lock
  {
    std::lock_guard lock(mutex_);
    const auto it = agents_.find(id);
    if (it == agents_.end()) return;
    gone = std::move(it->second);
    agents_.erase(it);
    metrics_.agents.store(static_cast<std::int64_t>(agents_.size()), std::memory_order_relaxed);
  }
  std::vector<std::shared_ptr<Connection>> viewers;
  {
    std::lock_guard lock(gone->viewers_mutex);
    gone->removed = true;
    viewers.swap(gone->viewers);
  }
  for (const auto& v : viewers) v->close(websocket::close_code::going_away, "the agent is gone");
}

std::shared_ptr<Agent> Hub::find(int id) const {
  std::lock_guard lock(mutex_);
  const auto it = agents_.find(id);
  return it == agents_.end() ? nullptr : it->second;
}

std::size_t Hub::size() const {
  std::lock_guard lock(mutex_);
  return agents_.size();
}

void Hub::start() {
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

void Hub::stop_frames() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    running_ = false;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Hub::frame(Agent& a) {
  std::lock_guard viewing(a.viewers_mutex);
  a.engine.update();
  metrics_.agent_frames.fetch_add(1, std::memory_order_relaxed);
  std::string block;
  for (Event& e : a.engine.poll_events()) {
    switch (e.kind) {
      case Event::Kind::kBmlFeedback: {
        if (is_block_progress(e, "start", block)) {
          const auto it = a.arrivals.find(block);
          if (it != a.arrivals.end()) {
            metrics_.feedback_latency.observe(
                std::chrono::duration<double>(SteadyClock::now() - it->second).count());
            a.arrivals.erase(it);
          }
        } else if (is_block_progress(e, "end", block)) {
          a.arrivals.erase(block);  // one that ended without starting (dropped, interrupted)
        }
        metrics_.feedback_sent.fetch_add(1, std::memory_order_relaxed);
        a.connection->send_text(std::move(e.text));
        break;
      }
      case Event::Kind::kSpeechStart:
        if (e.speech && !a.viewers.empty()) {
          const SpeechClip& clip = *e.speech;
          for (std::size_t first = 0; first < clip.samples.size(); first += kAudioChunk) {
            auto m = std::make_shared<const std::string>(
                encode_audio(clip, first, std::min(kAudioChunk, clip.samples.size() - first)));
            for (const auto& v : a.viewers) v->send(m, true);
          }
        }
        break;
      case Event::Kind::kSpeechStop:
        if (!a.viewers.empty()) {
          auto m = std::make_shared<const std::string>(encode_stop(e.time));
          for (const auto& v : a.viewers) v->send(m, true);
        }
        break;
      default:
        break;
    }
  }
  if (!a.viewers.empty()) {
    std::erase_if(a.viewers, [](const std::shared_ptr<Connection>& v) { return v->gone(); });
    auto m = std::make_shared<std::string>();
    encode_frame(a.engine.time(), a.engine.joint_rotations(), a.engine.root_translation(),
                 a.engine.face_weights(), *m);
    const std::shared_ptr<const std::string> shared = std::move(m);
    for (const auto& v : a.viewers) v->send(shared, true);
  }
}

void Hub::loop() {
  const auto period =
      std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(1.0 / fps_));
  auto due = SteadyClock::now();
  std::unique_lock lock(mutex_);
  while (running_) {
    tick_.clear();
    for (const auto& [id, a] : agents_) tick_.push_back(a);
    lock.unlock();
    for (const auto& a : tick_) {
      std::unique_lock agent(a->mutex, std::try_to_lock);
      if (!agent.owns_lock()) {
        metrics_.frames_skipped.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      frame(*a);
    }
    tick_.clear();  // (no agent outlives its removal here)
    metrics_.frames.fetch_add(1, std::memory_order_relaxed);
    due += period;
    const auto now = SteadyClock::now();
    if (now > due) {
      // Late: counted, and the next frame is due a period from now (the engines catch up on their clocks).
      metrics_.deadline_misses.fetch_add(1, std::memory_order_relaxed);
      due = now;
    }
    lock.lock();
    wake_.wait_until(lock, due, [this] { return !running_; });
  }
}

void Hub::interrupt_all(const std::string& by) {
  std::vector<std::shared_ptr<Agent>> all;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (const auto& [id, a] : agents_) all.push_back(a);
  }
  for (const auto& a : all) {
    std::lock_guard lock(a->mutex);
    a->engine.interrupt_all(by);
    // Its feedback goes out now; the close the server sends every connection next follows it.
    frame(*a);
  }
}

}  // namespace coverbal::serve
