// /stream of coverbal serve: an agent's live performance for a viewer — the hello naming the joints and
// face channels, a frame of every joint's rotation, the root and the face weights each tick, and the
// speech as PCM timed on the agent's clock (docs/serve.md's layout, decoded here independently).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "client.h"

namespace coverbal {
namespace {

using test::RunningServer;
using test::WsClient;

template <class T>
T at(const std::string& m, std::size_t offset) {
  T v;
  std::memcpy(&v, m.data() + offset, sizeof(T));
  return v;
}

TEST(ServeStream, SendsTheAgentsPoseFaceAndSpeech) {
  RunningServer s;
  WsClient agent, viewer;
  ASSERT_TRUE(agent.connect(s.port(), "/bml")) << agent.error;
  const auto hello = agent.receive();
  ASSERT_TRUE(hello);
  const std::size_t q = hello->find("stream=\"");
  ASSERT_NE(q, std::string::npos) << *hello;
  const std::string target = hello->substr(q + 8, hello->find('"', q + 8) - q - 8);
  EXPECT_FALSE(WsClient().connect(s.port(), "/stream?agent=999"));
  // Only the agent's own client knows its key: its id alone, or with another key, shows nothing.
  const std::size_t colon = target.find(':');
  ASSERT_NE(colon, std::string::npos) << target;
  const std::string key = target.substr(colon + 1);
  EXPECT_EQ(key.size(), 32u) << target;
  EXPECT_FALSE(WsClient().connect(s.port(), target.substr(0, colon)));
  std::string wrong = key;
  wrong[0] = wrong[0] == '0' ? '1' : '0';
  EXPECT_FALSE(WsClient().connect(s.port(), target.substr(0, colon + 1) + wrong));
  EXPECT_FALSE(WsClient().connect(s.port(), target.substr(0, colon + 1)));
  ASSERT_TRUE(viewer.connect(s.port(), target)) << viewer.error;
  const auto first = viewer.receive();
  ASSERT_TRUE(first);
  const nlohmann::json h = nlohmann::json::parse(*first);
  EXPECT_EQ(h.at("type"), "hello");
  const std::size_t joints = h.at("joints").size(), face = h.at("face").size();
  EXPECT_EQ(joints, 57u);
  EXPECT_GT(face, 0u);

  agent.send(
      "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"b\"><speech id=\"s1\"><text>Hello "
      "there, how are you?</text></speech><gesture id=\"g1\" lexeme=\"BEAT\" stroke=\"s1:start+0.6\"/>"
      "</bml>");
  int frames = 0;
  std::size_t samples = 0;
  double previous = -1.0, audio_start = -1.0, moved = 0.0, mouth = 0.0;
  int rate = 0;
  std::vector<float> rest;
  while (frames < 60 * 3) {
    const auto m = viewer.receive();
    ASSERT_TRUE(m) << viewer.error;
    ASSERT_TRUE(viewer.binary);
    ASSERT_GE(m->size(), 12u);
    const auto type = static_cast<std::uint8_t>((*m)[0]);
    if (type == 1) {
      ASSERT_EQ(at<std::uint32_t>(*m, 12), joints);
      ASSERT_EQ(at<std::uint32_t>(*m, 16), face);
      ASSERT_EQ(m->size(), 20 + joints * 16 + 12 + face * 4);
      const double t = at<double>(*m, 4);
      EXPECT_GT(t, previous);
      previous = t;
      std::vector<float> q(joints * 4);
      std::memcpy(q.data(), m->data() + 20, q.size() * 4);
      for (std::size_t j = 0; j < joints; ++j) {
        const float n = q[4 * j] * q[4 * j] + q[4 * j + 1] * q[4 * j + 1] + q[4 * j + 2] * q[4 * j + 2] +
                        q[4 * j + 3] * q[4 * j + 3];
        ASSERT_NEAR(n, 1.0f, 1e-3f);
      }
      if (rest.empty()) rest = q;
      for (std::size_t k = 0; k < q.size(); ++k) moved = std::max(moved, std::abs(double(q[k] - rest[k])));
      for (std::size_t k = 0; k < face; ++k) {
        const float w = at<float>(*m, 20 + joints * 16 + 12 + k * 4);
        ASSERT_GE(w, 0.0f);
        ASSERT_LE(w, 1.0f);
        mouth = std::max(mouth, double(w));
      }
      ++frames;
    } else if (type == 2) {
      const double start = at<double>(*m, 4);
      rate = static_cast<int>(at<std::uint32_t>(*m, 12));
      const std::uint32_t n = at<std::uint32_t>(*m, 16);
      ASSERT_EQ(m->size(), 20 + n * 2u);
      if (audio_start < 0) audio_start = start;
      EXPECT_NEAR(start, audio_start + static_cast<double>(samples) / rate, 1e-6);  // chunks follow on
      samples += n;
    } else {
      ADD_FAILURE() << "an unknown message type " << int(type);
    }
  }
  EXPECT_GT(rate, 0);
  EXPECT_GT(samples, static_cast<std::size_t>(rate));  // more than a second of speech
  EXPECT_GE(audio_start, 0.0);
  EXPECT_GT(moved, 0.05) << "the body did not move while it gestured";
  EXPECT_GT(mouth, 0.1) << "the face did not speak";
}

TEST(ServeStream, AViewerThatDoesNotReadIsDroppedAndTheAgentGoesOn) {
  serve::ServerOptions o;
  o.max_queue = 8;
  o.send_buffer = 8192;
  RunningServer s(o);
  WsClient agent, slow;
  ASSERT_TRUE(agent.connect(s.port(), "/bml"));
  const auto hello = agent.receive();
  ASSERT_TRUE(hello);
  const std::size_t q = hello->find("stream=\"");
  const std::string target = hello->substr(q + 8, hello->find('"', q + 8) - q - 8);
  // A viewer with a small receive buffer that never reads: its frames back up into its queue.
  ASSERT_TRUE(slow.connect(s.port(), target, {}, 4096)) << slow.error;
  const serve::Metrics& m = s.server().metrics();
  for (int i = 0; i < 600 && m.clients_dropped.load() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(m.clients_dropped.load(), 1u);
  EXPECT_EQ(m.viewers.load(), 0);
  // The agent it watched is served still.
  agent.send(
      "<bml xmlns=\"http://www.bml-initiative.org/bml/bml-1.0\" id=\"after\"><speech id=\"s1\"><text>Still "
      "here.</text></speech></bml>");
  bool ended = false;
  while (auto msg = agent.receive()) {
    if (msg->find("<blockProgress id=\"after:end\"") != std::string::npos) {
      ended = true;
      break;
    }
  }
  EXPECT_TRUE(ended) << agent.error;
}

}  // namespace
}  // namespace coverbal
