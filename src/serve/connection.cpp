#include "serve/connection.h"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>

namespace coverbal::serve {

Connection::Connection(Socket socket, std::size_t max_queue, Metrics& metrics)
    : socket_(std::move(socket)), max_queue_(max_queue), metrics_(metrics) {
  metrics_.connections.fetch_add(1, std::memory_order_relaxed);
}

Connection::~Connection() { metrics_.connections.fetch_sub(1, std::memory_order_relaxed); }

void Connection::send(std::shared_ptr<const std::string> message, bool binary) {
  push({std::move(message), binary, false, {}});
}

void Connection::close(websocket::close_code code, const std::string& reason) {
  Outgoing o;
  o.close = true;
  o.reason = websocket::close_reason(code, reason);
  push(std::move(o));
}

void Connection::push(Outgoing o) {
  boost::asio::post(socket_.get_executor(), [self = shared_from_this(), o = std::move(o)]() mutable {
    if (self->gone_ || self->closing_) return;
    if (o.close) {
      self->closing_ = true;
    } else if (self->queue_.size() >= self->max_queue_) {
      // It does not read what it is sent: dropped, so that it holds up nobody.
      self->metrics_.clients_dropped.fetch_add(1, std::memory_order_relaxed);
      self->finish();
      return;
    }
    self->queue_.push_back(std::move(o));
    if (!self->writing_) self->write_next();
  });
}

void Connection::drop() {
  boost::asio::post(socket_.get_executor(), [self = shared_from_this()] { self->finish(); });
}

void Connection::write_next() {
  if (gone_ || queue_.empty()) {
    writing_ = false;
    return;
  }
  writing_ = true;
  Outgoing& o = queue_.front();
  if (o.close) {
    socket_.async_close(o.reason, [self = shared_from_this()](beast::error_code) { self->finish(); });
    return;
  }
  socket_.binary(o.binary);
  // The handler holds the message: finish() may empty the queue while the write is under way.
  socket_.async_write(boost::asio::buffer(*o.data),
                      [self = shared_from_this(), data = o.data](beast::error_code ec, std::size_t) {
                        if (ec || self->gone_) return self->finish();
                        self->queue_.pop_front();
                        self->write_next();
                      });
}

void Connection::finish() {
  if (gone_) return;
  gone_ = true;
  closing_ = true;
  queue_.clear();
  beast::error_code ec;
  beast::get_lowest_layer(socket_).socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ec);
  beast::get_lowest_layer(socket_).socket().close(ec);
  if (on_gone_) {
    auto f = std::move(on_gone_);
    on_gone_ = nullptr;
    f();
  }
}

}  // namespace coverbal::serve
