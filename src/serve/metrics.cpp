#include "serve/metrics.h"

#include <cmath>
#include <cstdio>

namespace coverbal::serve {

void Histogram::observe(double seconds) {
  if (!(seconds >= 0.0)) seconds = 0.0;
  std::size_t b = 0;
  while (b < kBounds.size() && seconds > kBounds[b]) ++b;
  buckets_[b].fetch_add(1, std::memory_order_relaxed);
  count_.fetch_add(1, std::memory_order_relaxed);
  sum_us_.fetch_add(static_cast<std::uint64_t>(std::llround(std::min(seconds, 1e9) * 1e6)),
                    std::memory_order_relaxed);
}

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void metric(std::string& out, const char* name, const char* type, const char* help, double value) {
  out += std::string("# HELP ") + name + " " + help + "\n# TYPE " + name + " " + type + "\n" + name + " " +
         number(value) + "\n";
}

}  // namespace

void Histogram::write(std::string& out, const std::string& name) const {
  std::uint64_t cumulative = 0;
  for (std::size_t b = 0; b < kBounds.size(); ++b) {
    cumulative += buckets_[b].load(std::memory_order_relaxed);
    out += name + "_bucket{le=\"" + number(kBounds[b]) + "\"} " + std::to_string(cumulative) + "\n";
  }
  cumulative += buckets_[kBounds.size()].load(std::memory_order_relaxed);
  out += name + "_bucket{le=\"+Inf\"} " + std::to_string(cumulative) + "\n";
  out += name + "_sum " + number(static_cast<double>(sum_us_.load(std::memory_order_relaxed)) * 1e-6) + "\n";
  out += name + "_count " + std::to_string(cumulative) + "\n";
}

std::string Metrics::text() const {
  std::string out;
  const auto v = [](const auto& a) { return static_cast<double>(a.load(std::memory_order_relaxed)); };
  metric(out, "coverbal_agents", "gauge", "Agents connected to /bml.", v(agents));
  metric(out, "coverbal_viewers", "gauge", "Viewers connected to /stream.", v(viewers));
  metric(out, "coverbal_connections", "gauge", "Open TCP connections (HTTP and WebSocket).", v(connections));
  metric(out, "coverbal_connections_refused_total", "counter", "Connections refused past --max-connections.",
         v(connections_refused));
  metric(out, "coverbal_agents_total", "counter", "Agents ever connected.", v(agents_total));
  metric(out, "coverbal_agents_refused_total", "counter", "Agents refused past --max-agents.",
         v(agents_refused));
  metric(out, "coverbal_frames_total", "counter", "Frame-loop ticks.", v(frames));
  metric(out, "coverbal_agent_frames_total", "counter", "Agent frames run.", v(agent_frames));
  metric(out, "coverbal_frame_deadline_misses_total", "counter",
         "Frame-loop ticks that ended after the next one was due.", v(deadline_misses));
  metric(out, "coverbal_agent_frames_skipped_total", "counter",
         "Agent frames left out while the agent was being submitted to.", v(frames_skipped));
  metric(out, "coverbal_messages_received_total", "counter", "Messages received on /bml.", v(messages_in));
  metric(out, "coverbal_feedback_sent_total", "counter", "Feedback elements sent.", v(feedback_sent));
  metric(out, "coverbal_clients_dropped_total", "counter", "Clients dropped for not reading.",
         v(clients_dropped));
  metric(out, "coverbal_http_requests_total", "counter", "HTTP requests answered.", v(http_requests));
  out +=
      "# HELP coverbal_feedback_latency_seconds A block's arrival to its start feedback being sent.\n"
      "# TYPE coverbal_feedback_latency_seconds histogram\n";
  feedback_latency.write(out, "coverbal_feedback_latency_seconds");
  return out;
}

}  // namespace coverbal::serve
