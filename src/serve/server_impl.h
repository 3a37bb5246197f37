// The parts of a Server (server.h) its sessions share: the options, the network threads' context, the
// planning pool, the agents and the metrics.
#pragma once

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>
#include <memory>
#include <mutex>
#include <set>

#include "serve/agents.h"
#include "serve/server.h"

namespace coverbal::serve {

namespace net = boost::asio;
using tcp = net::ip::tcp;

struct Server::Impl {
  Impl(std::shared_ptr<const Model> model, const ServerOptions& options);

  // Whether a request's Host header (and a browser's Origin) names this server.
  bool host_allowed(std::string_view host) const;
  bool origin_allowed(std::string_view origin) const;

  void accept();
  void request_stop();
  // Answers a connection past max_connections with 503 and closes it.
  void refuse(tcp::socket s);
  // Agent `agent`'s engine has planned a chunk (called on its planning thread).
  void planned(int agent);

  std::shared_ptr<const Model> model;
  ServerOptions options;
  int max_connections;  // options.max_connections, or its default
  Metrics metrics;
  // Live mode: the viewer's page marked live (its script then follows /bml and /stream, docs/viewer.md) and
  // the avatar it animates (/avatar.glb), made once.
  std::string live_index;
  std::string avatar_glb;
  net::io_context io;
  tcp::acceptor acceptor;
  net::steady_timer accept_retry;
  std::uint16_t port = 0;
  net::thread_pool planning;
  Hub hub;
  std::atomic<bool> stopping{false};
  std::mutex stop_mutex;
  std::condition_variable stop_requested;
  bool stop_flag = false;
  // Every open WebSocket (closed with 1001 when the server stops).
  std::mutex connections_mutex;
  std::set<std::shared_ptr<Connection>> connections;
};

// Reads one HTTP request after another on `socket` and answers it, or hands it to /bml or /stream.
void start_http_session(tcp::socket socket, Server::Impl* server);

// Takes an accepted WebSocket on /bml (a new agent) or /stream?agent=N.
void start_bml_session(const std::shared_ptr<Connection>& c, Server::Impl* server);
void start_stream_session(const std::shared_ptr<Connection>& c, const std::shared_ptr<Agent>& agent,
                          Server::Impl* server);

}  // namespace coverbal::serve
