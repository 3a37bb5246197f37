#include "serve/server.h"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cctype>
#include <future>
#include <thread>

#include "avatar/viewer.h"
#include "common/error.h"
#include "render/avatar_file.h"
#include "serve/server_impl.h"

namespace coverbal::serve {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

const ServerOptions& checked(const ServerOptions& o) {
  if (o.max_agents < 1) throw Error("coverbal serve: --max-agents must be at least 1");
  if (o.max_connections < 0)
    throw Error("coverbal serve: --max-connections must be at least 1 (or 0: its default)");
  if (o.max_message < 1) throw Error("coverbal serve: --max-message must be at least 1 byte");
  if (!(o.fps >= 1.0 && o.fps <= 1000.0)) throw Error("coverbal serve: the frame rate must be 1..1000");
  if (o.max_queue < 1 || o.network_threads < 1 || o.planning_threads < 1 || o.send_buffer < 0)
    throw Error("coverbal serve: the queue and the thread pools need at least one place");
  return o;
}

}  // namespace

Server::Impl::Impl(std::shared_ptr<const Model> m, const ServerOptions& o)
    : model(std::move(m)),
      options(checked(o)),
      max_connections(options.max_connections > 0 ? options.max_connections : 2 * options.max_agents + 64),
      io(options.network_threads),
      acceptor(io),
      accept_retry(io),
      planning(static_cast<std::size_t>(options.planning_threads)),
      hub(model, options.engine, options.max_agents, options.fps, metrics, [this](int id) { planned(id); }) {
  if (!options.folder) {
    // Every agent's engine options, checked once now rather than at each connection.
    Engine probe(model, options.engine);
    const std::vector<std::uint8_t> glb = render::avatar_glb(*model);
    avatar_glb.assign(glb.begin(), glb.end());
    for (const avatar::ViewerFile& f : avatar::viewer_files()) {
      if (f.name != "index.html") continue;
      live_index = f.bytes;
      constexpr std::string_view kScript = "<script src=\"viewer.js\">";
      const std::size_t at = live_index.find(kScript);
      if (at != std::string::npos) live_index.insert(at, "<script>window.coverbalLive = true;</script>");
    }
  }
  beast::error_code ec;
  const auto address = net::ip::make_address(options.host, ec);
  if (ec) throw Error("coverbal serve: '" + options.host + "' is not an IP address to listen on");
  const tcp::endpoint at(address, options.port);
  acceptor.open(at.protocol(), ec);
  if (!ec) acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(at, ec);
  if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    throw Error("coverbal serve: cannot listen on " + options.host + ":" + std::to_string(options.port) +
                ": " + ec.message());
  }
  port = acceptor.local_endpoint().port();
}

bool Server::Impl::host_allowed(std::string_view header) const {
  std::string host = lower(header);
  // A name given with --allow-host, exactly as given (with its port, when it has one).
  for (const std::string& a : options.allowed_hosts) {
    if (lower(a) == host) return true;
  }
  // Without the port: "name:PORT", "[v6]:PORT"; the port, when given, must be ours.
  const std::size_t colon = host.rfind(':');
  if (colon != std::string::npos && host.find(']', colon) == std::string::npos) {
    if (host.substr(colon + 1) != std::to_string(port)) return false;
    host.resize(colon);
  }
  if (host.empty()) return false;
  if (host == lower(options.host) || "[" + lower(options.host) + "]" == host) return true;
  beast::error_code ec;
  const bool loopback = net::ip::make_address(options.host, ec).is_loopback();
  if (loopback && (host == "localhost" || host == "127.0.0.1" || host == "[::1]")) return true;
  return std::any_of(options.allowed_hosts.begin(), options.allowed_hosts.end(),
                     [&](const std::string& a) { return lower(a) == host; });
}

bool Server::Impl::origin_allowed(std::string_view origin) const {
  // "http://HOST[:PORT]" of a page this server served.
  for (const std::string_view scheme : {"http://", "https://"}) {
    if (origin.starts_with(scheme)) return host_allowed(origin.substr(scheme.size()));
  }
  return false;
}

void Server::Impl::accept() {
  acceptor.async_accept(net::make_strand(io), [this](beast::error_code ec, tcp::socket s) {
    if (stopping) return;
    if (!ec) {
      // Feedback is many small messages, each to arrive at once: no waiting to coalesce them (Nagle's
      // algorithm would hold one back until the client acknowledges the one before, 40 ms later).
      beast::error_code ignored;
      s.set_option(tcp::no_delay(true), ignored);
      if (options.send_buffer > 0)
        s.set_option(net::socket_base::send_buffer_size(options.send_buffer), ignored);
      if (metrics.connections.load(std::memory_order_relaxed) >= max_connections) {
        refuse(std::move(s));
      } else {
        start_http_session(std::move(s), this);
      }
    } else if (ec != net::error::operation_aborted) {
      // Out of file descriptors (or another failure of the listening socket): try again in a moment
      // rather than at once, which would spin.
      accept_retry.expires_after(std::chrono::milliseconds(100));
      accept_retry.async_wait([this](beast::error_code e) {
        if (!e && !stopping) accept();
      });
      return;
    }
    accept();
  });
}

void Server::Impl::refuse(tcp::socket s) {
  metrics.connections_refused.fetch_add(1, std::memory_order_relaxed);
  // A fresh socket's send buffer takes the short answer at once; written without waiting, then closed.
  static const std::string kBusy = [] {
    const std::string body = "coverbal serve has as many connections open as its --max-connections\n";
    return "HTTP/1.1 503 Service Unavailable\r\nServer: coverbal serve\r\nContent-Type: text/plain; "
           "charset=utf-8\r\nConnection: close\r\nRetry-After: 1\r\nContent-Length: " +
           std::to_string(body.size()) + "\r\n\r\n" + body;
  }();
  beast::error_code ec;
  s.non_blocking(true, ec);
  s.write_some(net::buffer(kBusy), ec);
  s.shutdown(tcp::socket::shutdown_both, ec);
  s.close(ec);
}

void Server::Impl::planned(int agent) {
  // On the planning pool: a frame of the agent now, so that a block that can begin begins (and says so)
  // without waiting for the next tick.
  net::post(planning, [this, agent] {
    const std::shared_ptr<Agent> a = hub.find(agent);
    if (!a) return;
    std::lock_guard lock(a->mutex);
    if (!stopping) hub.frame(*a);
  });
}

void Server::Impl::request_stop() {
  {
    std::lock_guard lock(stop_mutex);
    stop_flag = true;
  }
  stop_requested.notify_all();
}

Server::Server(std::shared_ptr<const Model> model, const ServerOptions& options)
    : impl_(std::make_unique<Impl>(std::move(model), options)) {}

Server::~Server() {
  stop();
  impl_->hub.stop_frames();
  impl_->planning.join();
}

std::uint16_t Server::port() const { return impl_->port; }
std::string Server::url() const {
  const std::string& h = impl_->options.host;
  return "http://" + (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" +
         std::to_string(impl_->port);
}
const Metrics& Server::metrics() const { return impl_->metrics; }
void Server::stop() { impl_->request_stop(); }

void Server::run(bool handle_signals, double for_seconds) {
  Impl& s = *impl_;
  auto work = net::make_work_guard(s.io);
  net::signal_set signals(s.io);
  if (handle_signals) {
    signals.add(SIGINT);
    signals.add(SIGTERM);
    signals.async_wait([&s](beast::error_code ec, int) {
      if (!ec) s.request_stop();
    });
  }
  s.accept();
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(s.options.network_threads));
  for (int i = 0; i < s.options.network_threads; ++i) threads.emplace_back([&s] { s.io.run(); });
  if (!s.options.folder) s.hub.start();
  {
    std::unique_lock lock(s.stop_mutex);
    if (for_seconds > 0)
      s.stop_requested.wait_for(lock, std::chrono::duration<double>(for_seconds),
                                [&s] { return s.stop_flag; });
    else
      s.stop_requested.wait(lock, [&s] { return s.stop_flag; });
  }
  // Stopping: no new connections, no more frames; every agent's blocks interrupted and their feedback sent;
  // every connection closed with 1001; then, within the timeout of a close, the network threads end.
  s.stopping = true;
  net::post(s.io, [&s, &signals] {
    beast::error_code ec;
    s.acceptor.close(ec);
    signals.cancel(ec);
  });
  s.hub.stop_frames();
  s.hub.interrupt_all("the server's shutdown");
  {
    std::lock_guard lock(s.connections_mutex);
    for (const auto& c : s.connections)
      c->close(websocket::close_code::going_away, "the server is shutting down");
  }
  const auto deadline = SteadyClock::now() + std::chrono::milliseconds(1500);
  for (;;) {
    {
      std::lock_guard lock(s.connections_mutex);
      if (s.connections.empty()) break;
    }
    if (SteadyClock::now() >= deadline) {
      std::lock_guard lock(s.connections_mutex);
      for (const auto& c : s.connections) c->drop();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  work.reset();
  s.io.stop();
  for (std::thread& t : threads) t.join();
  s.connections.clear();
}

}  // namespace coverbal::serve
