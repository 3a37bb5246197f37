// HTTP of coverbal serve and coverbal view: the Host header, the files served (and those never served),
// byte ranges, HEAD, /metrics, and clients that hold connections open without a word.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "avatar/viewer.h"
#include "client.h"
#include "serve/files.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using test::http_request;
using test::RunningServer;

TEST(ServeHttp, AnswersOnlyForItsOwnHost) {
  RunningServer s;
  const std::string port = std::to_string(s.port());
  EXPECT_EQ(http_request(s.port(), "/metrics").status, 200);
  EXPECT_EQ(http_request(s.port(), "/metrics", "localhost:" + port).status, 200);
  EXPECT_EQ(http_request(s.port(), "/metrics", "LOCALHOST:" + port).status, 200);
  EXPECT_EQ(http_request(s.port(), "/metrics", "127.0.0.1").status, 200);
  // DNS rebinding: a name that resolves to loopback is still another host.
  EXPECT_EQ(http_request(s.port(), "/metrics", "evil.example:" + port).status, 421);
  EXPECT_EQ(http_request(s.port(), "/metrics", "127.0.0.1:1").status, 421);
  EXPECT_EQ(http_request(s.port(), "/metrics", "").status, 200);  // (the client's default: 127.0.0.1:PORT)
  serve::ServerOptions o;
  o.allowed_hosts = {"agent.lab", "127.0.0.1:8000"};
  RunningServer named(o);
  EXPECT_EQ(http_request(named.port(), "/metrics", "agent.lab:" + std::to_string(named.port())).status, 200);
  EXPECT_EQ(http_request(named.port(), "/metrics", "agent.lab").status, 200);
  EXPECT_EQ(http_request(named.port(), "/metrics", "agent.lab:8001").status, 421);
  EXPECT_EQ(http_request(named.port(), "/metrics", "other.lab").status, 421);
  // A page of another port named with it (a client page served elsewhere) may open the WebSocket.
  test::WsClient page, other;
  EXPECT_TRUE(page.connect(named.port(), "/bml", {{"Origin", "http://127.0.0.1:8000"}})) << page.error;
  EXPECT_FALSE(other.connect(named.port(), "/bml", {{"Origin", "http://127.0.0.1:8001"}}));
  EXPECT_FALSE(other.connect(named.port(), "/bml", {{"Origin", "null"}}));  // a file or a sandboxed frame
}

TEST(ServeHttp, ServesTheViewerAndTheMetricsOnly) {
  RunningServer s;
  const test::HttpReply index = http_request(s.port(), "/");
  if (avatar::viewer_files().empty()) {
    EXPECT_EQ(index.status, 404);
    EXPECT_NE(index.body.find("setup-web.sh"), std::string::npos);
  } else {
    EXPECT_EQ(index.status, 200);
    EXPECT_EQ(index.headers.at("content-type"), "text/html; charset=utf-8");
    // The viewer's page, marked live.
    EXPECT_NE(index.body.find("<script>window.coverbalLive = true;</script><script src=\"viewer.js\">"),
              std::string::npos);
    for (const avatar::ViewerFile& f : avatar::viewer_files()) {
      if (f.name == "viewer.js") {
        EXPECT_EQ(http_request(s.port(), "/viewer.js").body, std::string(f.bytes));
      }
    }
  }
  const test::HttpReply glb = http_request(s.port(), "/avatar.glb");
  EXPECT_EQ(glb.status, 200);
  EXPECT_EQ(glb.headers.at("content-type"), "model/gltf-binary");
  EXPECT_EQ(glb.body.substr(0, 4), "glTF");
  for (const char* target : {"/.git/config", "/../CMakeLists.txt", "/etc/passwd", "/data/bml/targets.json"})
    EXPECT_EQ(http_request(s.port(), target).status, 404) << target;
  EXPECT_EQ(http_request(s.port(), "/metrics", "", test::http::verb::post).status, 405);
  EXPECT_EQ(http_request(s.port(), "/bml").status, 426);  // a WebSocket, not a page
  const test::HttpReply m = http_request(s.port(), "/metrics");
  for (const char* name :
       {"coverbal_agents ", "coverbal_frames_total ", "coverbal_frame_deadline_misses_total ",
        "coverbal_feedback_latency_seconds_bucket{le=\"0.02\"} ", "coverbal_feedback_latency_seconds_count "})
    EXPECT_NE(m.body.find(name), std::string::npos) << name;
}

class ServeFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("coverbal-view-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "out");
    write(dir / "out/index.html", "<html></html>");
    for (int i = 0; i < 100; ++i) bytes.push_back(static_cast<char>(i));
    write(dir / "out/speech.wav", bytes);
    write(dir / "out/.secret", "key");
    write(dir / "outside.txt", "not yours");
    fs::create_symlink(dir / "outside.txt", dir / "out/link.txt");
    serve::ServerOptions o;
    o.folder = dir / "out";
    server.emplace(o, nullptr);
  }
  void TearDown() override {
    server.reset();
    fs::remove_all(dir);
  }
  static void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
  std::uint16_t port() const { return server->port(); }

  fs::path dir;
  std::string bytes;
  std::optional<RunningServer> server;
};

TEST_F(ServeFolder, ServesTheFolderWithByteRanges) {
  const test::HttpReply whole = http_request(port(), "/speech.wav");
  EXPECT_EQ(whole.status, 200);
  EXPECT_EQ(whole.body, bytes);
  EXPECT_EQ(whole.headers.at("content-type"), "audio/wav");
  EXPECT_EQ(whole.headers.at("accept-ranges"), "bytes");
  EXPECT_EQ(http_request(port(), "/").body, "<html></html>");
  const auto range = [&](const std::string& r) {
    return http_request(port(), "/speech.wav", "", test::http::verb::get, {{"Range", r}});
  };
  test::HttpReply part = range("bytes=10-19");
  EXPECT_EQ(part.status, 206);
  EXPECT_EQ(part.body, bytes.substr(10, 10));
  EXPECT_EQ(part.headers.at("content-range"), "bytes 10-19/100");
  part = range("bytes=95-");
  EXPECT_EQ(part.body, bytes.substr(95));
  part = range("bytes=-3");
  EXPECT_EQ(part.body, bytes.substr(97));
  part = range("bytes=90-500");
  EXPECT_EQ(part.body, bytes.substr(90));
  EXPECT_EQ(range("bytes=100-").status, 416);
  EXPECT_EQ(range("bytes=-0").status, 416);
  // Headers this ignores (RFC 9110 allows it): the whole file.
  EXPECT_EQ(range("bytes=0-1,5-6").status, 200);
  EXPECT_EQ(range("bytes=7-3").status, 200);
  EXPECT_EQ(range("bytes=x-3").body, bytes);
  EXPECT_EQ(range("items=0-1").status, 200);  // another unit: the whole file
  const test::HttpReply head = http_request(port(), "/speech.wav", "", test::http::verb::head);
  EXPECT_EQ(head.status, 200);
  EXPECT_EQ(head.headers.at("content-length"), "100");
  EXPECT_TRUE(head.body.empty());
  // A HEAD that is refused has no body either (a keep-alive client would read it as the next response).
  test::net::io_context io;
  test::tcp::socket raw = test::connect_to(io, port());
  test::net::write(raw, test::net::buffer(std::string(
                            "HEAD /speech.wav HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n")));
  std::string answer;
  boost::system::error_code ec;
  char chunk[4096];
  for (std::size_t n; (n = raw.read_some(test::net::buffer(chunk), ec)) > 0 || !ec;) answer.append(chunk, n);
  EXPECT_EQ(answer.rfind("HTTP/1.1 421", 0), 0u) << answer;
  EXPECT_EQ(answer.substr(answer.find("\r\n\r\n") + 4), "") << "a body after a HEAD";
}

TEST_F(ServeFolder, ServesNothingBesideTheFolderNorItsDotfiles) {
  for (const char* target : {"/.secret", "/%2esecret", "/../outside.txt", "/%2e%2e/outside.txt", "/link.txt",
                             "/sub/../../outside.txt", "/nothing.txt", "/speech.wav%00", "/%zz", "metrics"})
    EXPECT_EQ(http_request(port(), target).status, 404) << target;
  EXPECT_EQ(http_request(port(), "/speech.wav", "evil.example").status, 421);
  test::WsClient ws;
  EXPECT_FALSE(ws.connect(port(), "/bml"));  // a folder has no agents
}

TEST(ServeFiles, ResolvesTargetsInsideTheFolderOnly) {
  const fs::path dir = fs::temp_directory_path() / ("coverbal-resolve-" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  std::ofstream(dir / "a/x.json") << "{}";
  EXPECT_EQ(serve::resolve_in(dir, "/a/x.json?v=2").value(), fs::canonical(dir / "a/x.json"));
  EXPECT_EQ(serve::resolve_in(dir, "//a//x.json").value(), fs::canonical(dir / "a/x.json"));
  EXPECT_FALSE(serve::resolve_in(dir, "/a"));  // a folder with no index.html
  EXPECT_FALSE(serve::resolve_in(dir, "/a/./x.json"));
  EXPECT_FALSE(serve::resolve_in(dir, ""));
  fs::remove_all(dir);
}

TEST(ServeHttp, ClientsThatSayNothingHoldUpNoOne) {
  serve::ServerOptions o;
  o.timeout = std::chrono::seconds(2);
  RunningServer s(o);
  // 40 connections that never send a request (and 5 that send half of one) stay open beside a client that
  // is answered; the silent ones are closed at the timeout.
  test::net::io_context io;
  std::vector<test::tcp::socket> silent;
  for (int i = 0; i < 40; ++i) silent.push_back(test::connect_to(io, s.port(), std::chrono::seconds(10)));
  for (int i = 0; i < 5; ++i) {
    silent.push_back(test::connect_to(io, s.port(), std::chrono::seconds(10)));
    test::net::write(silent.back(), test::net::buffer(std::string("GET /metrics HTTP/1.1\r\nHost: 12")));
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(http_request(s.port(), "/metrics").status, 200);
  for (auto& sock : silent) {
    char c;
    boost::system::error_code ec;
    sock.read_some(test::net::buffer(&c, 1), ec);
    EXPECT_TRUE(ec) << "a silent connection was not closed";
    EXPECT_NE(ec, test::net::error::would_block) << "still open after the timeout";
  }
}

// Past --max-connections a new connection gets 503 and is closed at once, while those open are served; once
// one closes, a new one is taken again.
TEST(ServeHttp, ConnectionsPastTheLimitAreRefusedAndTheOthersServed) {
  serve::ServerOptions o;
  o.max_connections = 4;
  RunningServer s(o);
  test::net::io_context io;
  std::vector<test::tcp::socket> open;
  for (int i = 0; i < 3; ++i) open.push_back(test::connect_to(io, s.port(), std::chrono::seconds(10)));
  // The fourth is a client that asks something on a connection it keeps.
  test::tcp::socket kept = test::connect_to(io, s.port(), std::chrono::seconds(10));
  // Until the server has taken all four, a fifth may still get through: wait for its count.
  for (int k = 0; k < 200 && s.server().metrics().connections.load() < 4; ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  // The fifth is answered at once, before it asks (so read, not written to: what it sent after the close
  // would reset the connection).
  test::tcp::socket fifth = test::connect_to(io, s.port(), std::chrono::seconds(10));
  std::string answer;
  for (;;) {
    char chunk[512];
    boost::system::error_code ec;
    const std::size_t n = fifth.read_some(test::net::buffer(chunk), ec);
    answer.append(chunk, n);
    if (ec) break;
  }
  EXPECT_EQ(answer.rfind("HTTP/1.1 503 ", 0), 0u) << answer;
  EXPECT_NE(answer.find("--max-connections"), std::string::npos) << answer;
  // The connections open are served.
  test::http::request<test::http::string_body> req{test::http::verb::get, "/metrics", 11};
  req.set(test::http::field::host, "127.0.0.1:" + std::to_string(s.port()));
  test::http::write(kept, req);
  test::beast::flat_buffer buffer;
  test::http::response<test::http::string_body> res;
  test::http::read(kept, buffer, res);
  EXPECT_EQ(res.result_int(), 200u);
  EXPECT_NE(res.body().find("coverbal_connections_refused_total 1"), std::string::npos) << res.body();
  // One goes: a new one is taken.
  open.pop_back();
  bool served = false;
  for (int k = 0; k < 100 && !served; ++k) {
    served = http_request(s.port(), "/metrics").status == 200;
    if (!served) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(served);
}

}  // namespace
}  // namespace coverbal
