// HTTP on `coverbal serve` and `coverbal view` (docs/serve.md, "HTTP"): one request after another per
// connection, each within the timeout; the Host header checked; GET and HEAD of the viewer's files (or a
// render folder's), /metrics; an upgrade to /bml or /stream handed to its WebSocket session.
#include <boost/asio/dispatch.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <charconv>

#include "avatar/viewer.h"
#include "serve/files.h"
#include "serve/server_impl.h"

namespace coverbal::serve {

namespace http = beast::http;

namespace {

// A byte range of a file, as basic_file_body reads it: the file seeked to the range's first byte, its size
// the range's length.
class RangeFile {
 public:
  using native_handle_type = beast::file::native_handle_type;
  bool is_open() const { return file_.is_open(); }
  void close(beast::error_code& ec) { file_.close(ec); }
  void open(char const* path, beast::file_mode mode, beast::error_code& ec) {
    file_.open(path, mode, ec);
    if (!ec) length_ = file_.size(ec);
  }
  // Reads bytes [first, first + length) only.
  void limit(std::uint64_t first, std::uint64_t length, beast::error_code& ec) {
    file_.seek(first, ec);
    length_ = length;
  }
  std::uint64_t size(beast::error_code& ec) const {
    ec = {};
    return length_;
  }
  std::uint64_t pos(beast::error_code& ec) const { return file_.pos(ec); }
  void seek(std::uint64_t offset, beast::error_code& ec) { file_.seek(offset, ec); }
  std::size_t read(void* buffer, std::size_t n, beast::error_code& ec) const {
    return file_.read(buffer, n, ec);
  }
  std::size_t write(void const*, std::size_t, beast::error_code& ec) {
    ec = beast::errc::make_error_code(beast::errc::bad_file_descriptor);
    return 0;
  }
  native_handle_type native_handle() const { return file_.native_handle(); }

 private:
  beast::file file_;
  std::uint64_t length_ = 0;
};

using RangeBody = http::basic_file_body<RangeFile>;

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Server::Impl* server) : stream_(std::move(socket)), server_(server) {
    server_->metrics.connections.fetch_add(1, std::memory_order_relaxed);
  }
  ~HttpSession() { server_->metrics.connections.fetch_sub(1, std::memory_order_relaxed); }
  HttpSession(const HttpSession&) = delete;
  HttpSession& operator=(const HttpSession&) = delete;

  void read() {
    parser_.emplace();
    parser_->header_limit(std::uint32_t{8} * 1024);
    parser_->body_limit(std::uint64_t{16} * 1024);
    stream_.expires_after(server_->options.timeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream) return shut();
    if (ec) {
      if (ec == http::error::header_limit || ec == http::error::body_limit)
        return reply(text(http::status::payload_too_large, "request too large\n", false));
      return shut();  // a timeout, a reset, garbage: nothing to answer
    }
    server_->metrics.http_requests.fetch_add(1, std::memory_order_relaxed);
    http::request<http::string_body>& req = parser_->get();
    const bool keep = req.keep_alive();
    const bool head = req.method() == http::verb::head;
    if (!server_->host_allowed(req[http::field::host])) {
      return reply(
          text(http::status::misdirected_request, "this server does not answer for that host\n", keep), head);
    }
    const std::string_view target = req.target();
    const std::string_view path = target.substr(0, target.find('?'));
    if (websocket::is_upgrade(req)) return upgrade(path, target);
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      auto r = text(http::status::method_not_allowed, "GET or HEAD only\n", keep);
      r.set(http::field::allow, "GET, HEAD");
      return reply(std::move(r));
    }
    if (server_->options.folder) return folder_file(req, head);
    if (path == "/metrics") {
      auto r = text(http::status::ok, server_->metrics.text(), keep);
      r.set(http::field::content_type, "text/plain; version=0.0.4; charset=utf-8");
      return reply(std::move(r), head);
    }
    if (path == "/bml" || path == "/stream")
      return reply(text(http::status::upgrade_required, "a WebSocket endpoint\n", keep), head);
    const std::string_view name = path == "/" ? "index.html" : path.substr(1);
    const auto bytes = [&](std::string_view body, std::string_view type) {
      http::response<http::span_body<char const>> r{http::status::ok, req.version()};
      r.set(http::field::content_type, type);
      r.set(http::field::cache_control, "no-cache");
      r.body() = {body.data(), body.size()};
      r.keep_alive(keep);
      r.prepare_payload();
      reply(std::move(r), head);
    };
    if (name == "avatar.glb") return bytes(server_->avatar_glb, content_type(name));
    if (name == "index.html" && !server_->live_index.empty())
      return bytes(server_->live_index, content_type(name));
    for (const avatar::ViewerFile& f : avatar::viewer_files()) {
      if (f.name == name) return bytes(f.bytes, content_type(f.name));
    }
    if (avatar::viewer_files().empty() && name == "index.html")
      return reply(text(http::status::not_found,
                        "the browser viewer was not built into this coverbal (run scripts/setup-web.sh and "
                        "build again); /bml and /stream work without it\n",
                        keep),
                   head);
    return reply(text(http::status::not_found, "not found\n", keep), head);
  }

  void folder_file(const http::request<http::string_body>& req, bool head) {
    const bool keep = req.keep_alive();
    const auto file = resolve_in(*server_->options.folder, req.target());
    if (!file) return reply(text(http::status::not_found, "not found\n", keep), head);
    beast::error_code ec;
    RangeFile f;
    f.open(file->c_str(), beast::file_mode::scan, ec);
    if (ec) return reply(text(http::status::not_found, "not found\n", keep), head);
    const std::uint64_t size = f.size(ec);
    ByteRange range;
    const RangeAnswer answer = parse_range(req[http::field::range], size, range);
    if (answer == RangeAnswer::kUnsatisfiable) {
      auto r = text(http::status::range_not_satisfiable, "", keep);
      r.set(http::field::content_range, "bytes */" + std::to_string(size));
      return reply(std::move(r), head);
    }
    http::response<RangeBody> r{
        answer == RangeAnswer::kRange ? http::status::partial_content : http::status::ok, req.version()};
    if (answer == RangeAnswer::kRange) {
      f.limit(range.first, range.last - range.first + 1, ec);
      r.set(http::field::content_range, "bytes " + std::to_string(range.first) + "-" +
                                            std::to_string(range.last) + "/" + std::to_string(size));
    }
    if (!ec) r.body().reset(std::move(f), ec);
    if (ec) return reply(text(http::status::internal_server_error, "cannot read the file\n", keep), head);
    r.set(http::field::content_type, content_type(file->filename().string()));
    r.set(http::field::accept_ranges, "bytes");
    r.set(http::field::cache_control, "no-cache");
    r.keep_alive(keep);
    r.prepare_payload();
    reply(std::move(r), head);
  }

  void upgrade(std::string_view path, std::string_view target) {
    http::request<http::string_body> req = parser_->release();
    const bool live = !server_->options.folder;
    const auto refuse = [&](http::status s, std::string why) { reply(text(s, std::move(why), false)); };
    if (!live || (path != "/bml" && path != "/stream")) return refuse(http::status::not_found, "not found\n");
    if (req.count(http::field::origin) && !server_->origin_allowed(req[http::field::origin]))
      return refuse(http::status::forbidden, "a page of another site may not open this WebSocket\n");
    std::shared_ptr<Agent> viewed;
    if (path == "/stream") {
      // agent=ID:KEY, as the agent's first message names it; a wrong key is told as no agent.
      const std::size_t q = target.find("agent=");
      int id = 0;
      std::string_view key;
      if (q != std::string_view::npos) {
        std::string_view v = target.substr(q + 6);
        v = v.substr(0, v.find('&'));
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), id);
        if (ec == std::errc() && end < v.data() + v.size() && *end == ':')
          key = v.substr(static_cast<std::size_t>(end - v.data()) + 1);
      }
      viewed = server_->hub.find(id);
      if (!viewed || !viewed->key_matches(key))
        return refuse(http::status::not_found, "no agent " + std::to_string(id) +
                                                   " with that key (/stream?agent=ID:KEY, as the agent's "
                                                   "first message names it)\n");
    } else if (static_cast<int>(server_->hub.size()) >= server_->hub.max_agents()) {
      server_->metrics.agents_refused.fetch_add(1, std::memory_order_relaxed);
      return refuse(http::status::service_unavailable,
                    "coverbal serve: " + std::to_string(server_->hub.max_agents()) +
                        " agents are connected, as many as --max-agents allows; try again later\n");
    }
    stream_.expires_never();
    auto c = std::make_shared<Connection>(Socket(std::move(stream_)), server_->options.max_queue,
                                          server_->metrics);
    Socket& ws = c->socket();
    websocket::stream_base::timeout t;
    t.handshake_timeout = server_->options.timeout;
    t.idle_timeout = server_->options.timeout;
    t.keep_alive_pings = true;
    ws.set_option(t);
    ws.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& r) { r.set(http::field::server, "coverbal serve"); }));
    ws.read_message_max(0);  // the session counts the bytes itself, to warn before it closes
    Server::Impl* server = server_;
    ws.async_accept(req, [c, server, viewed, bml = path == "/bml"](beast::error_code ec) {
      if (ec) return c->drop();
      if (bml)
        start_bml_session(c, server);
      else
        start_stream_session(c, viewed, server);
    });
  }

  http::response<http::string_body> text(http::status s, std::string body, bool keep) {
    http::response<http::string_body> r{s, 11};
    r.set(http::field::content_type, "text/plain; charset=utf-8");
    r.body() = std::move(body);
    r.keep_alive(keep);
    r.prepare_payload();
    return r;
  }

  template <class Body>
  void reply(http::response<Body>&& response, bool head = false) {
    response.set(http::field::server, "coverbal serve");
    const bool close = !response.keep_alive();
    if (head) {
      // The head as a GET would have it, without the body.
      auto h = std::make_shared<http::response<http::empty_body>>(response.result(), response.version());
      h->base() = response.base();
      auto sr = std::make_shared<http::response_serializer<http::empty_body>>(*h);
      http::async_write_header(stream_, *sr,
                               [self = shared_from_this(), h, sr, close](beast::error_code ec, std::size_t) {
                                 self->written(ec, close);
                               });
      return;
    }
    auto r = std::make_shared<http::response<Body>>(std::move(response));
    http::async_write(stream_, *r, [self = shared_from_this(), r, close](beast::error_code ec, std::size_t) {
      self->written(ec, close);
    });
  }

  void written(beast::error_code ec, bool close) {
    if (ec || close) return shut();
    read();
  }

  void shut() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  Server::Impl* server_;
};

}  // namespace

void start_http_session(tcp::socket socket, Server::Impl* server) {
  std::make_shared<HttpSession>(std::move(socket), server)->read();
}

}  // namespace coverbal::serve
