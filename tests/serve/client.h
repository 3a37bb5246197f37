// A blocking HTTP and WebSocket client for the tests of coverbal serve (Boost.Beast, as the server), every
// read bounded by a timeout so that a server that does not answer fails a test instead of hanging it; and a
// server run on a thread of the test.
#pragma once

#include <sys/socket.h>
#include <sys/time.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "serve/server.h"

namespace coverbal::test {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

// Connects to 127.0.0.1:port; reads time out after `timeout` (SO_RCVTIMEO), failing with an error.
// With receive_buffer, the socket's receive buffer is that small (a client that reads slowly fills it soon).
inline tcp::socket connect_to(net::io_context& io, std::uint16_t port,
                              std::chrono::milliseconds timeout = std::chrono::seconds(20),
                              int receive_buffer = 0) {
  tcp::socket s(io);
  s.open(tcp::v4());
  if (receive_buffer > 0) s.set_option(net::socket_base::receive_buffer_size(receive_buffer));
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  timeval tv{static_cast<time_t>(timeout.count() / 1000),
             static_cast<suseconds_t>(timeout.count() % 1000 * 1000)};
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return s;
}

struct HttpReply {
  int status = 0;
  std::map<std::string, std::string> headers;  // lower-case names
  std::string body;
  std::string error;  // the connection failed
};

inline HttpReply http_request(std::uint16_t port, const std::string& target, const std::string& host = "",
                              http::verb method = http::verb::get,
                              const std::map<std::string, std::string>& headers = {}) {
  HttpReply out;
  try {
    net::io_context io;
    tcp::socket s = connect_to(io, port);
    http::request<http::string_body> req{method, target, 11};
    req.set(http::field::host, host.empty() ? "127.0.0.1:" + std::to_string(port) : host);
    for (const auto& [k, v] : headers) req.set(k, v);
    req.prepare_payload();
    http::write(s, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(64 << 20);
    parser.skip(method == http::verb::head);
    http::read(s, buffer, parser);
    const auto& res = parser.get();
    out.status = static_cast<int>(res.result_int());
    for (const auto& f : res) {
      std::string name(f.name_string());
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      out.headers[name] = std::string(f.value());
    }
    out.body = res.body();
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

// A WebSocket client: connect(), then send and receive text messages.
class WsClient {
 public:
  explicit WsClient(std::chrono::milliseconds timeout = std::chrono::seconds(20)) : timeout_(timeout) {}
  // Opens ws://127.0.0.1:port + target; on a refused handshake the HTTP status is in refused_status.
  bool connect(std::uint16_t port, const std::string& target,
               const std::map<std::string, std::string>& headers = {}, int receive_buffer = 0) {
    try {
      ws_.emplace(connect_to(io_, port, timeout_, receive_buffer));
      ws_->set_option(websocket::stream_base::decorator([headers](websocket::request_type& r) {
        for (const auto& [k, v] : headers) r.set(k, v);
      }));
      websocket::response_type res;
      ws_->handshake(res, "127.0.0.1:" + std::to_string(port), target);
      return true;
    } catch (const beast::system_error& e) {
      error = e.code().message();
      return false;
    }
  }
  void send(const std::string& text) {
    ws_->text(true);
    ws_->write(net::buffer(text));
  }
  // The next message, or none once the connection is closed or none came within the timeout (error says
  // which: "timed out", and the read goes on with the next call).
  std::optional<std::string> receive() {
    if (!reading_) {
      reading_ = true;
      done_ = false;
      buffer_.clear();
      ws_->async_read(buffer_, [this](beast::error_code ec, std::size_t) {
        done_ = true;
        ec_ = ec;
      });
    }
    io_.restart();
    io_.run_for(timeout_);
    if (!done_) {
      error = "timed out";
      return std::nullopt;
    }
    reading_ = false;
    if (ec_) {
      error = ec_.message();
      if (ec_ == websocket::error::closed) close_code = static_cast<int>(ws_->reason().code);
      return std::nullopt;
    }
    binary = !ws_->got_text();
    return beast::buffers_to_string(buffer_.data());
  }
  websocket::stream<tcp::socket>& stream() { return *ws_; }

  std::string error;
  int close_code = 0;
  bool binary = false;

 private:
  std::chrono::milliseconds timeout_;
  net::io_context io_;
  std::optional<websocket::stream<tcp::socket>> ws_;
  beast::flat_buffer buffer_;
  bool reading_ = false, done_ = false;
  beast::error_code ec_;
};

// A server serving on a thread of its own from construction to destruction.
class RunningServer {
 public:
  explicit RunningServer(serve::ServerOptions o = {}, std::shared_ptr<const Model> model = Model::builtin()) {
    o.port = 0;
    server_ = std::make_unique<serve::Server>(std::move(model), o);
    thread_ = std::thread([this] { server_->run(false); });
  }
  ~RunningServer() { stop(); }
  void stop() {
    if (!thread_.joinable()) return;
    server_->stop();
    thread_.join();
  }
  std::uint16_t port() const { return server_->port(); }
  serve::Server& server() { return *server_; }

 private:
  std::unique_ptr<serve::Server> server_;
  std::thread thread_;
};

}  // namespace coverbal::test
