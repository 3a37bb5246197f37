// coverbal's HTTP and WebSocket service (docs/serve.md), on Boost.Beast and Boost.Asio: `coverbal serve`
// (the live realizer: /bml, /stream, /metrics and the viewer at /) and `coverbal view` (a render's folder).
// A client of the engine like the command line: every agent is an Engine on the wall clock, all sharing one
// Model; one frame-loop thread runs every agent's frame at the frame rate and pushes its feedback; messages
// are read and answered on a small pool of network threads, and submitted (planned) on a pool of their own,
// so neither a slow client nor a long plan holds up the frames.
#pragma once

#include <coverbal/engine.h>
#include <coverbal/model.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "serve/metrics.h"

namespace coverbal::serve {

// The XML namespace of what /bml sends besides BML feedback (the first message, naming the agent).
inline constexpr std::string_view kServeNamespace = "urn:coverbal:serve";

struct ServerOptions {
  std::string host = "127.0.0.1";  // the address listened on (loopback unless told otherwise)
  std::uint16_t port = 8080;       // 0: a free one (port() says which)
  // Host header names accepted besides the address itself (and localhost, 127.0.0.1 and [::1] on loopback),
  // with or without the port; a request naming another host is refused (421), against DNS rebinding. A
  // browser's WebSocket must come from a page of an accepted host (its Origin).
  std::vector<std::string> allowed_hosts;
  // A render's folder to serve (coverbal view): its files but dotfiles, nothing else; no /bml or /stream.
  std::optional<std::filesystem::path> folder;
  int max_agents = 64;  // /bml connections at once; past it a new one is refused
  // Open TCP connections at once (HTTP and WebSocket, of every kind); past it a new one gets 503 and is
  // closed at once, so that no crowd of clients exhausts the process's file descriptors. 0: twice
  // max_agents and 64 more (an agent, a viewer of it, and pages).
  int max_connections = 0;
  std::size_t max_message = 1 << 20;  // bytes of one message; past it a warning and close 1009
  std::size_t max_queue = 4096;       // messages waiting to be sent to one client; past it dropped
  // The kernel's send buffer of each connection in bytes (0: the system's, which grows to megabytes): what a
  // client that does not read holds in the kernel before its queue fills and it is dropped.
  int send_buffer = 0;
  std::chrono::milliseconds timeout{30000};  // a handshake, a request, an unanswered ping
  double fps = 60.0;                         // frames per second of the frame loop
  int network_threads = 1;
  int planning_threads = 2;
  EngineOptions engine;  // every agent's (its clock is the wall clock)
};

class Server {
 public:
  // Listens at once (throws coverbal::Error when it cannot: the address is taken, or not one).
  Server(std::shared_ptr<const Model> model, const ServerOptions& options);
  ~Server();  // stop(), then waits
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  std::uint16_t port() const;
  // The address as a browser opens it: http://127.0.0.1:PORT
  std::string url() const;

  // Serves until stop() (from any thread, or SIGINT/SIGTERM when handle_signals): every agent's running
  // blocks are interrupted (BEHAVIOR_INTERRUPTED, their end sent), every connection closed with 1001
  // (going away), then it returns. At most `for_seconds` (0: no limit).
  void run(bool handle_signals, double for_seconds = 0.0);
  void stop();

  const Metrics& metrics() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace coverbal::serve
