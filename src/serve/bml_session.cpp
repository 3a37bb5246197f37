// /bml (docs/serve.md): one agent per connection. Every text message is a BML block or a MURML document,
// submitted to the agent on the planning pool; the feedback goes back from the frame loop. A message that is
// neither gets warningFeedback PARSING_FAILURE; one over the limit a warning and close 1009. The reading
// counts the bytes itself so that the warning goes out before the close.
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include "bml/feedback.h"
#include "bml/reader.h"
#include "serve/server_impl.h"
#include "serve/stream.h"

namespace coverbal::serve {

namespace {

// A warningFeedback element (BML 1.0) of `id` and `type` saying `text`.
std::string warning(const std::string& id, bml::WarningType type, const std::string& text) {
  bml::Feedback f;
  f.kind = bml::Feedback::Kind::kWarning;
  f.id = id;
  f.warning = type;
  f.text = text;
  return bml::to_xml(f);
}

class BmlSession : public std::enable_shared_from_this<BmlSession> {
 public:
  BmlSession(std::shared_ptr<Connection> c, Server::Impl* server, std::shared_ptr<Agent> agent)
      : c_(std::move(c)), server_(server), agent_(std::move(agent)) {}

  void read() {
    c_->socket().async_read_some(
        buffer_, std::size_t{64} * 1024,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

 private:
  void on_read(beast::error_code ec) {
    if (ec) return c_->drop();
    Socket& ws = c_->socket();
    if (buffer_.size() > server_->options.max_message) {
      c_->send_text(warning("", bml::WarningType::kParsingFailure,
                            "a message of over " + std::to_string(server_->options.max_message) +
                                " bytes: coverbal serve takes messages up to its --max-message"));
      c_->close(websocket::close_code::too_big, "message too big");
      return;
    }
    if (!ws.is_message_done()) return read();
    if (!ws.got_text()) {
      buffer_.consume(buffer_.size());
      c_->send_text(warning("", bml::WarningType::kParsingFailure,
                            "a binary message: /bml takes BML or MURML as text"));
      return read();
    }
    server_->metrics.messages_in.fetch_add(1, std::memory_order_relaxed);
    std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    const auto arrived = SteadyClock::now();
    // Submitted in order: the next message is read once this one is queued with its agent.
    boost::asio::post(server_->planning, [self = shared_from_this(), text = std::move(text), arrived] {
      self->submit(text, arrived);
      boost::asio::post(self->c_->socket().get_executor(), [self] { self->read(); });
    });
  }

  void submit(const std::string& text, SteadyClock::time_point arrived) {
    const bml::Root root = bml::root_of(text);
    std::lock_guard lock(agent_->mutex);
    // (Checked under the lock: a shutdown interrupts every agent under it, and nothing may begin after.)
    if (server_->stopping) return;
    const std::string name = "message" + std::to_string(++agent_->messages);
    if (root.name == "definition" || root.name == "utterance") {  // MURML
      const SubmitResult r = agent_->engine.submit_murml(text, name);
      if (!r.ok()) {
        std::string why;
        for (const spec::Diagnostic& d : r.diagnostics) why += (why.empty() ? "" : "\n") + spec::to_string(d);
        agent_->connection->send_text(warning(name, bml::WarningType::kParsingFailure, why));
      }
      server_->hub.frame(*agent_);
      return;
    }
    // A block, or what is none (its PARSING_FAILURE comes as the engine's feedback).
    if (root.name == "bml" && !root.id.empty()) agent_->arrivals[root.id] = arrived;
    const SubmitResult r = agent_->engine.submit_bml(text, name);
    if (!r.ok()) agent_->arrivals.erase(root.id);
    // A frame now: what the block begins with (its prediction and start, or its warnings) goes out at once,
    // not up to a frame later.
    server_->hub.frame(*agent_);
  }

  std::shared_ptr<Connection> c_;
  Server::Impl* server_;
  std::shared_ptr<Agent> agent_;
  beast::flat_buffer buffer_;
};

}  // namespace

void start_bml_session(const std::shared_ptr<Connection>& c, Server::Impl* server) {
  std::shared_ptr<Agent> agent = server->hub.add(c);
  if (!agent) {
    if (server->stopping) return c->close(websocket::close_code::going_away, "the server is shutting down");
    server->metrics.agents_refused.fetch_add(1, std::memory_order_relaxed);
    c->close(websocket::close_code::try_again_later, "as many agents as --max-agents allows");
    return;
  }
  {
    std::lock_guard lock(server->connections_mutex);
    server->connections.insert(c);
  }
  const int id = agent->id;
  c->on_gone([server, wc = std::weak_ptr<Connection>(c), id] {
    server->hub.remove(id);
    std::lock_guard lock(server->connections_mutex);
    server->connections.erase(wc.lock());
  });
  // The first message names the agent and where to watch it (/stream?agent=ID:KEY).
  c->send_text("<coverbal:agent xmlns:coverbal=\"" + std::string(kServeNamespace) + "\" id=\"" +
               std::to_string(id) + "\" stream=\"/stream?agent=" + std::to_string(id) + ":" + agent->key +
               "\"/>");
  std::make_shared<BmlSession>(c, server, std::move(agent))->read();
}

namespace {

// /stream: only sends; what it reads is the client's close (and pongs).
class StreamSession : public std::enable_shared_from_this<StreamSession> {
 public:
  explicit StreamSession(std::shared_ptr<Connection> c) : c_(std::move(c)) {}
  void read() {
    c_->socket().async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->c_->drop();
      self->buffer_.consume(self->buffer_.size());
      self->read();
    });
  }

 private:
  std::shared_ptr<Connection> c_;
  beast::flat_buffer buffer_;
};

}  // namespace

void start_stream_session(const std::shared_ptr<Connection>& c, const std::shared_ptr<Agent>& agent,
                          Server::Impl* server) {
  {
    std::lock_guard lock(server->connections_mutex);
    server->connections.insert(c);
  }
  server->metrics.viewers.fetch_add(1, std::memory_order_relaxed);
  c->on_gone([server, wc = std::weak_ptr<Connection>(c)] {
    server->metrics.viewers.fetch_sub(1, std::memory_order_relaxed);
    std::lock_guard lock(server->connections_mutex);
    server->connections.erase(wc.lock());
  });
  c->socket().read_message_max(4096);
  // (The model's names, as every agent's engine orders them: no need of the agent's lock, which a submit
  // may hold.)
  c->send_text(stream_hello(agent->id, server->options.fps, server->model->joint_names(),
                            server->model->face_channels()));
  if (!agent->add_viewer(c)) {
    c->close(websocket::close_code::going_away, "the agent is gone");
    return;
  }
  std::make_shared<StreamSession>(c)->read();
}

}  // namespace coverbal::serve
