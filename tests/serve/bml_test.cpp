// /bml of coverbal serve: each connection an agent, its feedback pushed as it happens, one element a
// message; bad input answered with a warning and the connection kept (or, past the size limit, closed with
// 1009); past --max-agents a new agent refused; clients that do not read hold up no one; a shutdown
// interrupts what runs and closes with 1001.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "client.h"

namespace coverbal {
namespace {

using test::RunningServer;
using test::WsClient;

std::string block(const std::string& id, const std::string& body, const std::string& composition = "") {
  return "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"" + id + "\"" +
         (composition.empty() ? "" : " composition=\"" + composition + "\"") + ">" + body + "</bml>";
}

const std::string kSpeech = "<speech id=\"s1\"><text>Hello <sync id=\"a\"/> there.</text></speech>";

// Messages until one contains `until` (kept), or none comes within the client's timeout.
std::vector<std::string> receive_until(WsClient& c, const std::string& until) {
  std::vector<std::string> got;
  while (auto m = c.receive()) {
    got.push_back(*m);
    if (m->find(until) != std::string::npos) break;
  }
  return got;
}

bool has(const std::vector<std::string>& messages, const std::string& part) {
  for (const std::string& m : messages)
    if (m.find(part) != std::string::npos) return true;
  return false;
}

std::size_t index_of(const std::vector<std::string>& messages, const std::string& part) {
  for (std::size_t i = 0; i < messages.size(); ++i)
    if (messages[i].find(part) != std::string::npos) return i;
  return messages.size();
}

// Connects to /bml and reads the agent's hello; returns its id (0 when it failed).
int open_agent(WsClient& c, std::uint16_t port) {
  if (!c.connect(port, "/bml")) return 0;
  const auto hello = c.receive();
  if (!hello || hello->find("<coverbal:agent") != 0) return 0;
  return std::stoi(hello->substr(hello->find("id=\"") + 4));
}

TEST(ServeBml, PushesEveryFeedbackElementAsItsOwnMessageInOrder) {
  RunningServer s;
  WsClient c;
  ASSERT_GT(open_agent(c, s.port()), 0) << c.error;
  c.send(block("bml1", kSpeech + "<gesture id=\"g1\" lexeme=\"BEAT\" stroke=\"s1:a\"/>"));
  const std::vector<std::string> got = receive_until(c, "<blockProgress id=\"bml1:end\"");
  ASSERT_TRUE(has(got, "bml1:end")) << c.error;
  for (const std::string& m : got) {
    EXPECT_EQ(m.front(), '<');
    EXPECT_EQ(m.find('<', 1) == std::string::npos || m.starts_with("<predictionFeedback") ||
                  m.starts_with("<warningFeedback"),
              true)
        << "one element a message: " << m;
  }
  const std::vector<std::string> order = {"<predictionFeedback", "bml1:start\"", "bml1:s1:start",
                                          "bml1:g1:stroke\"",    "bml1:s1:a\"",  "bml1:s1:end",
                                          "bml1:g1:end",         "bml1:end"};
  std::size_t last = 0;
  for (const std::string& part : order) {
    const std::size_t i = index_of(got, part);
    ASSERT_LT(i, got.size()) << part << " never came";
    EXPECT_GE(i, last) << part << " out of order";
    last = i;
  }
  EXPECT_FALSE(has(got, "warningFeedback"));
}

// A block with speech begins once its agent has planned it, and its start goes out then, not at the frame
// loop's next tick: at 1 frame a second, each of five starts arrives well within its second (waiting for the
// tick, a start would come 0.5 s late on average; all five under 0.5 s by chance one time in 32).
TEST(ServeBml, AStartGoesOutWhenTheBlockIsPlannedNotAtTheNextTick) {
  serve::ServerOptions o;
  o.fps = 1.0;
  RunningServer s(o);
  WsClient c;
  ASSERT_GT(open_agent(c, s.port()), 0) << c.error;
  for (int k = 0; k < 5; ++k) {
    const std::string id = "b" + std::to_string(k);
    const auto sent = std::chrono::steady_clock::now();
    c.send(block(id, "<speech id=\"s1\"><text>Number " + std::to_string(k) + ".</text></speech>"));
    const auto got = receive_until(c, id + ":start\"");
    ASSERT_TRUE(has(got, "<blockProgress id=\"" + id + ":start\"")) << c.error;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count(), 0.5) << id;
    receive_until(c, id + ":end\"");
  }
}

TEST(ServeBml, AnswersBadMessagesWithAWarningAndStaysUsable) {
  RunningServer s;
  WsClient c;
  ASSERT_GT(open_agent(c, s.port()), 0) << c.error;
  c.send("garbage <<<");
  auto got = receive_until(c, "warningFeedback");
  ASSERT_TRUE(has(got, "type=\"PARSING_FAILURE\"")) << c.error;
  EXPECT_TRUE(has(got, "message1:1:")) << got.back();  // FILE:LINE:COLUMN, the message named by its number
  // MURML that does not resolve: the diagnostics in the warning.
  c.send(
      "<definition><utterance><specification>Hi <time id=\"t1\"/> there.</specification>"
      "<behaviorspec id=\"g\"><gesture><affiliate onset=\"t9\"/></gesture></behaviorspec>"
      "</utterance></definition>");
  got = receive_until(c, "warningFeedback");
  ASSERT_TRUE(has(got, "id=\"message2\" type=\"PARSING_FAILURE\"")) << c.error;
  EXPECT_TRUE(has(got, "message2:")) << got.back();
  // A binary message is no block.
  c.stream().binary(true);
  c.stream().write(test::net::buffer(std::string("\x01\x02", 2)));
  got = receive_until(c, "warningFeedback");
  EXPECT_TRUE(has(got, "a binary message")) << c.error;
  // And the agent performs what comes next.
  c.send(block("ok", kSpeech));
  got = receive_until(c, "ok:end");
  EXPECT_TRUE(has(got, "<blockProgress id=\"ok:end\"")) << c.error;
  EXPECT_FALSE(has(got, "warningFeedback")) << got.front();
}

TEST(ServeBml, AMessageOverTheLimitIsWarnedOfAndClosedWith1009) {
  serve::ServerOptions o;
  o.max_message = 1000;
  RunningServer s(o);
  WsClient c;
  ASSERT_GT(open_agent(c, s.port()), 0) << c.error;
  c.send(block("big", "<speech id=\"s1\"><text>" + std::string(5000, 'a') + "</text></speech>"));
  const auto warning = c.receive();
  ASSERT_TRUE(warning) << c.error;
  EXPECT_NE(warning->find("over 1000 bytes"), std::string::npos) << *warning;
  EXPECT_FALSE(c.receive());
  EXPECT_EQ(c.close_code, 1009) << c.error;
  // Others are served.
  WsClient d;
  EXPECT_GT(open_agent(d, s.port()), 0) << d.error;
}

TEST(ServeBml, RefusesAnAgentPastMaxAgentsClearly) {
  serve::ServerOptions o;
  o.max_agents = 2;
  RunningServer s(o);
  WsClient a, b, c;
  ASSERT_GT(open_agent(a, s.port()), 0);
  ASSERT_GT(open_agent(b, s.port()), 0);
  EXPECT_FALSE(c.connect(s.port(), "/bml"));
  const test::HttpReply refused = test::http_request(s.port(), "/bml", "", test::http::verb::get,
                                                     {{"Upgrade", "websocket"},
                                                      {"Connection", "Upgrade"},
                                                      {"Sec-WebSocket-Version", "13"},
                                                      {"Sec-WebSocket-Key", "dGhlIHNhbXBsZSBub25jZQ=="}});
  EXPECT_EQ(refused.status, 503);
  EXPECT_NE(refused.body.find("--max-agents"), std::string::npos) << refused.body;
  // One goes, another may come.
  a.stream().close(test::websocket::close_code::normal);
  bool admitted = false;
  for (int i = 0; i < 200 && !admitted; ++i) {
    WsClient d;
    admitted = open_agent(d, s.port()) > 0;
    if (!admitted) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(admitted);
}

TEST(ServeBml, RefusesAWebSocketOfAPageOfAnotherSite) {
  RunningServer s;
  WsClient evil, own;
  EXPECT_FALSE(evil.connect(s.port(), "/bml", {{"Origin", "http://evil.example"}}));
  EXPECT_TRUE(own.connect(s.port(), "/bml", {{"Origin", "http://127.0.0.1:" + std::to_string(s.port())}}))
      << own.error;
}

TEST(ServeBml, TwentyClientsAtOnceEachGetTheirOwnFeedbackInOrder) {
  RunningServer s;
  constexpr int kClients = 20;
  std::vector<std::vector<std::string>> got(kClients);
  std::vector<std::string> errors(kClients);
  std::vector<std::thread> threads;
  for (int i = 0; i < kClients; ++i) {
    threads.emplace_back([&, i] {
      WsClient c(std::chrono::seconds(60));
      if (open_agent(c, s.port()) == 0) {
        errors[i] = "no agent: " + c.error;
        return;
      }
      const std::string a = "c" + std::to_string(i) + "a", b = "c" + std::to_string(i) + "b";
      c.send(block(a, "<speech id=\"s1\"><text>One.</text></speech>"));
      c.send(block(b, "<speech id=\"s1\"><text>Two.</text></speech>", "APPEND"));
      got[i] = receive_until(c, b + ":end\"");
      if (!has(got[i], b + ":end\"")) errors[i] = "no end: " + c.error;
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < kClients; ++i) {
    ASSERT_TRUE(errors[i].empty()) << "client " << i << ": " << errors[i];
    const std::string a = "c" + std::to_string(i) + "a", b = "c" + std::to_string(i) + "b";
    for (const std::string& m : got[i]) {
      if (m.find("id=\"c") == std::string::npos) continue;
      EXPECT_TRUE(m.find("\"" + a) != std::string::npos || m.find("\"" + b) != std::string::npos)
          << "client " << i << " got another's feedback: " << m;
    }
    const std::vector<std::string> order = {a + ":start\"", a + ":s1:end", a + ":end\"",
                                            b + ":start\"", b + ":s1:end", b + ":end\""};
    std::size_t last = 0;
    for (const std::string& part : order) {
      const std::size_t k = index_of(got[i], part);
      ASSERT_LT(k, got[i].size()) << part;
      EXPECT_GE(k, last) << part;
      last = k;
    }
  }
}

TEST(ServeBml, ClientsThatDoNotReadHoldUpNoOne) {
  RunningServer s;
  // 40 agents that are sent feedback and never read it, and a half-open connection (TCP, no handshake).
  std::vector<std::unique_ptr<WsClient>> slow;
  for (int i = 0; i < 40; ++i) {
    slow.push_back(std::make_unique<WsClient>());
    ASSERT_GT(open_agent(*slow.back(), s.port()), 0);
    slow.back()->send(block("slow", kSpeech));
  }
  test::net::io_context io;
  test::tcp::socket half = test::connect_to(io, s.port());
  WsClient c;
  ASSERT_GT(open_agent(c, s.port()), 0) << c.error;
  c.send(block("quick", kSpeech));
  const std::vector<std::string> got = receive_until(c, "quick:end\"");
  EXPECT_TRUE(has(got, "<blockProgress id=\"quick:end\"")) << c.error;
}

TEST(ServeBml, AShutdownInterruptsWhatRunsAndClosesWith1001) {
  auto s = std::make_unique<RunningServer>();
  WsClient c;
  ASSERT_GT(open_agent(c, s->port()), 0);
  c.send(block("long",
               "<speech id=\"s1\"><text>This is a sentence that runs for a good while, on and on, "
               "until it is cut off.</text></speech>"));
  auto got = receive_until(c, "long:s1:start");
  ASSERT_TRUE(has(got, "long:s1:start")) << c.error;
  std::thread stopper([&] { s->stop(); });
  while (auto m = c.receive()) got.push_back(*m);
  stopper.join();
  EXPECT_EQ(c.close_code, 1001) << c.error;
  const std::size_t interrupted = index_of(got, "type=\"BEHAVIOR_INTERRUPTED\"");
  ASSERT_LT(interrupted, got.size());
  EXPECT_NE(got[interrupted].find("the server's shutdown"), std::string::npos) << got[interrupted];
  EXPECT_LT(interrupted, index_of(got, "<blockProgress id=\"long:end\""));
  EXPECT_LT(index_of(got, "<blockProgress id=\"long:end\""), got.size());
  EXPECT_FALSE(has(got, "long:s1:end"));  // cut off
}

}  // namespace
}  // namespace coverbal
