// The BMLRealizerTester scenarios performed live: each on its own /bml connection (its own agent), its
// files sent one after another as a client sends them, the feedback received as it happens on the wall
// clock (a block of 5 s takes 5 s), and judged by tests/bml_judge as the offline renders are. Several
// scenarios run at once, as several clients would.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "bml_judge/feedback.h"
#include "bml_judge/judge.h"
#include "bml_judge/scenario.h"
#include "client.h"
#include "realizer/corpus.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;

using test::kCorpus;
using test::slurp;

// Scenarios that pass offline but not always live, and why: their blocks work only when they arrive at the
// same instant, as render submits them (not required to pass here; reported).
const std::map<std::string, std::string> kOfflineOnly = {
    {"asap/parametervaluechange",
     "bml2 changes the volume of bml1:speech1 from its start on; live it arrives after that phrase began, "
     "and "
     "coverbal hands a phrase's audio out whole as it begins, so it can only warn (CANNOT_CREATE_BEHAVIOR)"},
};

// Performs a scenario through /bml: the verdict, or why it could not be run.
std::string perform(const bml_judge::Scenario& s, std::uint16_t port, bool& passed) {
  passed = false;
  test::WsClient c(std::chrono::milliseconds(500));
  if (!c.connect(port, "/bml")) return "FAIL " + s.name + "\n  cannot connect: " + c.error;
  std::set<std::string> open;  // the blocks with an id not yet ended
  bool anonymous = false;
  for (const bml_judge::Case& k : s.cases) {
    for (const bml_judge::Block& b : k.blocks) {
      if (b.has_id) open.insert(b.id);
      anonymous = anonymous || !b.has_id;
    }
  }
  for (const fs::path& f : s.files) c.send(slurp(f));
  // Until every block has ended and nothing more comes for a while (a block without id: a while longer);
  // at most a minute.
  bml_judge::Feedback feedback;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  int quiet = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const auto m = c.receive();
    if (!m) {
      if (c.error != "timed out") return "FAIL " + s.name + "\n  the connection failed: " + c.error;
      if (open.empty() && ++quiet >= (anonymous ? 4 : 1)) break;
      continue;
    }
    quiet = 0;
    if (m->starts_with("<coverbal:agent")) continue;  // the hello, no feedback
    std::vector<bml_judge::FeedbackItem> items;
    try {
      items = bml_judge::parse_feedback_elements(*m, s.name);
    } catch (const bml_judge::FeedbackError& e) {
      return "FAIL " + s.name + "\n  " + e.what();
    }
    for (const auto& item : items) {
      if (item.kind == bml_judge::FeedbackKind::kBlockEnd) open.erase(item.block);
    }
    feedback.add(std::move(items));
  }
  if (!open.empty()) return "FAIL " + s.name + "\n  no end within a minute of " + *open.begin();
  const bml_judge::Verdict v = bml_judge::judge(s, feedback);
  passed = v.passed();
  return v.to_string();
}

TEST(ServeLive, TheCorpusScenariosPassTheJudgeLive) {
  serve::ServerOptions o;
  test::RunningServer server(o);
  const std::vector<bml_judge::Scenario> all = bml_judge::scenarios(kCorpus);
  ASSERT_GE(all.size(), 40u);
  std::mutex mutex;
  std::vector<std::string> passed;
  std::size_t next = 0;
  std::vector<std::thread> clients;
  for (int k = 0; k < 6; ++k) {
    clients.emplace_back([&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard lock(mutex);
          if (next >= all.size()) return;
          i = next++;
        }
        bool ok = false;
        const std::string verdict = perform(all[i], server.port(), ok);
        std::lock_guard lock(mutex);
        std::cout << verdict << "\n";
        if (ok) passed.push_back(all[i].name);
      }
    });
  }
  for (auto& t : clients) t.join();
  std::cout << passed.size() << " of " << all.size() << " scenarios pass live\n";
  for (const std::string& name : test::kPassing) {
    if (kOfflineOnly.count(name)) continue;
    EXPECT_NE(std::find(passed.begin(), passed.end(), name), passed.end()) << name << " passes offline";
  }
}

}  // namespace
}  // namespace coverbal
