// coverbal::Model: built once from the data files (the built-in ones or a caller's in their place), shared
// by any number of engines.
#include <coverbal/engine.h>
#include <coverbal/error.h>
#include <coverbal/model.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/embedded_data.h"
#include "production/model_parts.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// data/skeleton.json with every offset (and the height) scaled by `factor`.
std::string scaled_skeleton(double factor) {
  json j = json::parse(data::file("skeleton.json"));
  j["height"] = j["height"].get<double>() * factor;
  for (auto& joint : j["joints"]) {
    for (auto& v : joint["offset"]) v = v.get<double>() * factor;
    if (joint.contains("end_site")) {
      for (auto& v : joint["end_site"]) v = v.get<double>() * factor;
    }
  }
  for (auto& v : j["head_top"]) v = v.get<double>() * factor;
  return j.dump();
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Model, TheBuiltInModelIsBuiltOnceAndNamesItsJointsAndChannels) {
  const auto a = Model::builtin();
  const auto b = Model::builtin();
  EXPECT_EQ(a.get(), b.get());
  ASSERT_EQ(a->joint_names().size(), 57u);
  EXPECT_EQ(a->joint_names()[0], "humanoid_root");
  EXPECT_EQ(a->face_channels().size(), a->parts().face.channels().size());
  EXPECT_EQ(Model::file_paths().size(), 13u);
  for (const std::string_view path : Model::file_paths()) EXPECT_NO_THROW(data::file(path)) << path;
}

TEST(Model, ACallersFileReplacesTheBuiltInOneAndEverythingIsPlacedOnThatBody) {
  const auto tall = Model::from_files({{"skeleton.json", scaled_skeleton(1.2)}});
  const auto& builtin = Model::builtin()->parts();
  const auto& parts = tall->parts();
  EXPECT_NEAR(parts.skeleton.height(), 1.2f * builtin.skeleton.height(), 1e-4f);
  const int wrist = parts.skeleton.require("r_wrist");
  EXPECT_NEAR(parts.skeleton.rest_positions()[wrist].y(), 1.2f * builtin.skeleton.rest_positions()[wrist].y(),
              1e-4f);
  // The vocabulary is placed on the tall body: its chest is higher.
  ASSERT_TRUE(parts.body_vocabulary.height("LocChest") && builtin.body_vocabulary.height("LocChest"));
  EXPECT_NEAR(*parts.body_vocabulary.height("LocChest"), 1.2f * *builtin.body_vocabulary.height("LocChest"),
              1e-3f);
  EXPECT_EQ(&parts.body_vocabulary.skeleton(), &parts.skeleton);
}

TEST(Model, BadFilesAreErrorsNamingTheFile) {
  EXPECT_NE(message_of([] {
              Model::from_files({{"skeleton.jsn", "{}"}});
            }).find("skeleton.jsn"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              Model::from_files({{"skeleton.json", "{ not json"}});
            }).find("skeleton.json"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              Model::from_files({{"production/production.json", "{}"}});
            }).find("production/production.json"),
            std::string::npos);
}

// data/skeleton.json with `change` applied to the joint named `name`.
std::string changed_skeleton(const std::string& name, const std::function<void(json&)>& change) {
  json j = json::parse(data::file("skeleton.json"));
  for (auto& joint : j["joints"]) {
    if (joint["name"] == name) change(joint);
  }
  return j.dump();
}

TEST(Model, ABodyAnEngineCannotDriveIsRefusedWhenTheModelIsMade) {
  // Each skeleton reads well on its own; the engine needs more of it: a jaw that is a hinge, both eyes, arms
  // with a length. The model is refused (by the vocabulary placed on the body, or by an engine's body parts
  // built once), never an engine made of it later.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {changed_skeleton("temporomandibular",
                        [](json& joint) {
                          joint["limits"] = json::parse(
                              R"({"type": "euler", "axes": [{"axis": "x", "min": 0, "max": 28}]})");
                        }),
       "temporomandibular"},
      {changed_skeleton("l_eyeball_joint", [](json& joint) { joint["name"] = "l_eye"; }),
       "no joint named 'l_eyeball_joint'"},
      {changed_skeleton("r_wrist",
                        [](json& joint) {
                          joint["offset"] = json::array({0.0, 0.0, 0.0});
                        }),
       "must have a length"},
  };
  for (const auto& [skeleton, expected] : cases) {
    const std::string message = message_of([&] { Model::from_files({{"skeleton.json", skeleton}}); });
    ASSERT_FALSE(message.empty()) << expected;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

TEST(Model, AFolderLaidOutAsDataReplacesTheFilesItHolds) {
  const fs::path dir = fs::temp_directory_path() / ("coverbal-model-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "avatar");
  std::ofstream(dir / "skeleton.json") << scaled_skeleton(0.9);
  std::ofstream(dir / "avatar" / "body.json") << "not the model's: left alone";
  const auto small = Model::load(dir);
  EXPECT_NEAR(small->parts().skeleton.height(), 0.9f * Model::builtin()->parts().skeleton.height(), 1e-4f);
  // A .json file no data file is named like is an error (a misspelt name would otherwise be ignored).
  std::ofstream(dir / "skeletons.json") << "{}";
  EXPECT_NE(message_of([&] { Model::load(dir); }).find("skeletons.json"), std::string::npos);
  fs::remove(dir / "skeletons.json");
  std::ofstream(dir / "skeleton.json") << "[]";
  EXPECT_NE(message_of([&] { Model::load(dir); }).find((dir / "skeleton.json").string()), std::string::npos);
  EXPECT_NE(message_of([&] { Model::load(dir / "missing"); }).find("not a folder"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Model, EnginesShareOneModelAndPerformOnTheirOwn) {
  const auto tall = Model::from_files({{"skeleton.json", scaled_skeleton(1.1)}});
  Engine a(tall), b(tall);
  EXPECT_EQ(a.model(), tall);
  EXPECT_EQ(b.model(), tall);
  const std::string text =
      "<definition><utterance><specification>Hello <time id=\"a\"/> there <time id=\"b\"/></specification>"
      "<behaviorspec id=\"g\"><gesture><affiliate onset=\"a\" end=\"b\"/><constraints><parallel>"
      "<static slot=\"HandShape\" value=\"BSflat\"/>"
      "<static slot=\"HandLocation\" value=\"LocChest LocCenterRight LocNorm\"/>"
      "</parallel></constraints></gesture></behaviorspec></utterance></definition>";
  ASSERT_TRUE(a.submit_murml(text, "a.xml").ok());
  int words = 0;
  while (!a.idle() && a.time() < 30.0) {
    a.advance(1.0 / 60.0);
    b.advance(1.0 / 60.0);
    for (const Event& e : a.poll_events()) words += e.kind == Event::Kind::kWord ? 1 : 0;
    EXPECT_TRUE(b.poll_events().empty());
  }
  EXPECT_TRUE(a.idle());
  EXPECT_EQ(words, 2);
  EXPECT_TRUE(b.idle());
}

}  // namespace
}  // namespace coverbal

namespace coverbal {
namespace {

TEST(Model, ACallersGestuaryReplacesTheBuiltInLexemes) {
  const auto model = Model::from_files({{"bml/gestuary.xml", R"(<gestures>
  <gesture id="BOW" scope="head">
    <constraints>
      <dynamic slot="Neck" scope="neck">
        <dynamicElement type="linear"><value type="start" name="0 0 1"/><value type="end" name="0 -0.5 1"/></dynamicElement>
      </dynamic>
    </constraints>
  </gesture>
</gestures>)"}});
  const auto& gestuary = model->parts().gestuary;
  ASSERT_EQ(gestuary.lexemes().size(), 1u);
  EXPECT_EQ(gestuary.lexemes()[0].name, "BOW");
  EXPECT_GT(Model::builtin()->parts().gestuary.lexemes().size(), 10u);
  try {
    Model::from_files({{"bml/gestuary.xml", "<gestures>\n  <gesture scope=\"head\"/>\n</gestures>"}});
    ADD_FAILURE() << "a gestuary without lexeme names was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bml/gestuary.xml:2:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coverbal
