// What `coverbal serve` counts, shown at /metrics in Prometheus' text format (docs/serve.md): the agents
// connected, the frames run and the frame-loop deadlines missed, the messages and feedback sent, the clients
// dropped, and the latency of feedback (a block's arrival to its start being sent). Counted from any thread
// without locks.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

namespace coverbal::serve {

// A histogram of durations in seconds with fixed buckets (their upper bounds in kBounds).
class Histogram {
 public:
  static constexpr std::array<double, 16> kBounds = {0.0005, 0.001, 0.002, 0.003, 0.005, 0.0075, 0.01, 0.015,
                                                     0.02,   0.03,  0.05,  0.1,   0.2,   0.5,    1.0,  5.0};
  void observe(double seconds);
  // Prometheus lines for metric `name` (cumulative buckets, +Inf, _sum, _count).
  void write(std::string& out, const std::string& name) const;
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }

 private:
  std::array<std::atomic<std::uint64_t>, kBounds.size() + 1> buckets_{};  // the last: above every bound
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> sum_us_{0};  // microseconds
};

struct Metrics {
  std::atomic<std::int64_t> agents{0};                // connected to /bml now
  std::atomic<std::int64_t> viewers{0};               // connected to /stream now
  std::atomic<std::int64_t> connections{0};           // open TCP connections now (HTTP and WebSocket)
  std::atomic<std::uint64_t> connections_refused{0};  // past --max-connections
  std::atomic<std::uint64_t> agents_total{0};         // ever connected
  std::atomic<std::uint64_t> agents_refused{0};       // past --max-agents
  std::atomic<std::uint64_t> frames{0};               // frame-loop ticks
  std::atomic<std::uint64_t> agent_frames{0};         // agent frames run (a tick runs one per agent)
  std::atomic<std::uint64_t> deadline_misses{0};      // ticks that ended after the next tick was due
  std::atomic<std::uint64_t> frames_skipped{0};   // agent frames left out: the agent was being submitted to
  std::atomic<std::uint64_t> messages_in{0};      // text messages received on /bml
  std::atomic<std::uint64_t> feedback_sent{0};    // feedback elements queued to clients
  std::atomic<std::uint64_t> clients_dropped{0};  // for not reading (their queue was full)
  std::atomic<std::uint64_t> http_requests{0};
  Histogram feedback_latency;  // a block's arrival to its start being sent

  // The Prometheus text exposition of everything above.
  std::string text() const;
};

}  // namespace coverbal::serve
