// One WebSocket connection's sending side (docs/serve.md, "Flow control"): messages are queued from any
// thread and written one after another on the connection's strand; a client that stops reading is dropped
// once max_queue messages wait for it, so it holds up nobody. Closing is queued behind what waits.
#pragma once

#include <atomic>
#include <boost/asio/strand.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket/stream.hpp>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "serve/metrics.h"

namespace coverbal::serve {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
using Socket = websocket::stream<beast::tcp_stream>;

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(Socket socket, std::size_t max_queue, Metrics& metrics);
  ~Connection();  // (counted in Metrics::connections while it lives)
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  Socket& socket() { return socket_; }
  // Queues a message (thread-safe); nothing once closing or closed.
  void send(std::shared_ptr<const std::string> message, bool binary);
  void send_text(std::string message) {
    send(std::make_shared<const std::string>(std::move(message)), false);
  }
  // Queues a close with `code` behind the messages waiting (thread-safe); once the close is done (or the
  // client is gone) the socket is shut.
  void close(websocket::close_code code, const std::string& reason = {});
  // Shuts the socket at once (thread-safe): what waits is not sent.
  void drop();
  // Called once, on the strand, when the connection is over (closed, dropped, failed).
  void on_gone(std::function<void()> f) { on_gone_ = std::move(f); }
  bool gone() const { return gone_; }

 private:
  struct Outgoing {
    std::shared_ptr<const std::string> data;
    bool binary = false;
    bool close = false;
    websocket::close_reason reason;
  };
  void push(Outgoing o);
  void write_next();
  void finish();

  Socket socket_;
  std::size_t max_queue_;
  Metrics& metrics_;
  std::deque<Outgoing> queue_;  // on the strand
  bool writing_ = false;
  bool closing_ = false;
  std::atomic<bool> gone_{false};
  std::function<void()> on_gone_;
};

}  // namespace coverbal::serve
