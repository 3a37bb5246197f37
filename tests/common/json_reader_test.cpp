// The data files' JSON reader: typed values with their paths, unknown keys refused wherever a loader did not
// ask for them, and every problem a coverbal::Error naming the file and the place.
#include "common/json_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/error.h"

namespace coverbal::data {
namespace {

using ::testing::HasSubstr;

// The message of the error reading `text` with `load`, or "" when it reads.
template <class Load>
std::string error_of(const std::string& text, Load load) {
  try {
    read_json(text, "t.json", load);
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a coverbal::Error: ") + e.what();
  }
  return "";
}

std::string error_of(const std::string& text) {
  return error_of(text, [](const JsonObject&) {});
}

TEST(JsonReader, ReadsTypedValues) {
  const std::string text = R"({"name": "arm", "n": 3, "x": -0.25, "on": true, "v": [1, 2.5, 3],
    "names": ["a", "b"], "inner": {"k": null}, "list": [{"a": 1}, {"a": 2}]})";
  read_json(text, "t.json", [](const JsonObject& root) {
    EXPECT_EQ(root.string("name"), "arm");
    EXPECT_EQ(root.integer("n", 0, 10), 3);
    EXPECT_EQ(root.number("x", -1, 1), -0.25);
    EXPECT_TRUE(root.boolean("on"));
    EXPECT_EQ(root.numbers<3>("v", 0, 5), (std::array<double, 3>{1, 2.5, 3}));
    EXPECT_EQ(root.at("names").strings(), (std::vector<std::string>{"a", "b"}));
    EXPECT_TRUE(root.object("inner").at("k").is_null());
    double sum = 0;
    for (const JsonValue v : root.array("list")) sum += v.object().number("a", 0, 5);
    EXPECT_EQ(sum, 3);
    EXPECT_EQ(root.array("list")[1].path(), "list[1]");
    EXPECT_EQ(root.object("inner").at("k").path(), "inner.k");
  });
}

TEST(JsonReader, ReturnsWhatTheLoaderReturns) {
  EXPECT_EQ(
      read_json(R"({"a": 7})", "t.json", [](const JsonObject& root) { return root.integer("a", 0, 9); }), 7);
}

TEST(JsonReader, UnknownKeysAreErrorsWithTheirPath) {
  const std::string text = R"({"joints": [{"limits": {"kind": "hinge"}}, {"limits": {"knd": "hinge"}}]})";
  auto load = [](const JsonObject& root) {
    for (const JsonValue j : root.array("joints")) {
      const JsonObject limits = j.object().object("limits");
      limits.string_or("kind", "free");
      limits.number_or("min", -180, 180, 0);
      limits.finish();
    }
  };
  EXPECT_EQ(error_of(text, load), "t.json: joints[1].limits.knd: unknown key (expected kind, min)");
  EXPECT_EQ(error_of(R"({"joints": [], "extra": 1})", load), "t.json: extra: unknown key (expected joints)");
}

TEST(JsonReader, AForgottenFinishStillFailsOnceTheLoaderReturns) {
  // The loader never calls finish() and never looks at "b": read_json checks every object afterwards.
  EXPECT_EQ(error_of(R"({"a": {"x": 1, "y": 2}, "b": {"z": 3}})",
                     [](const JsonObject& root) {
                       root.object("a").number("x", 0, 9);
                       root.object("b").number("z", 0, 9);
                     }),
            "t.json: a.y: unknown key (expected x)");
  EXPECT_EQ(error_of(R"({"a": {"x": 1}, "b": {"z": 3}})",
                     [](const JsonObject& root) { root.object("a").number("x", 0, 9); }),
            "t.json: b: unknown key (expected a)");
  // An object the loader reached without reading any of its keys.
  EXPECT_EQ(error_of(R"({"a": [{"x": 1}]})", [](const JsonObject& root) { root.array("a"); }),
            "t.json: a[0].x: unknown key (this object takes no keys)");
  // finish() reports before the loader goes on: a value the loader would refuse next comes second.
  EXPECT_EQ(error_of(R"({"a": 1, "typo": 2})",
                     [](const JsonObject& root) {
                       root.number("a", 0, 9);
                       root.finish();
                       root.fail("not reached");
                     }),
            "t.json: typo: unknown key (expected a)");
}

TEST(JsonReader, LeaveRestLeavesTheUnaskedToAnotherLoader) {
  // What was not asked, and everything inside it, counts as read; what was asked is still checked.
  EXPECT_EQ(error_of(R"({"a": {"x": 1, "y": {"deep": [{"z": 1}]}}, "b": [{"c": 2}], "d": 3})",
                     [](const JsonObject& root) {
                       const JsonObject a = root.object("a");
                       a.number("x", 0, 9);
                       a.leave_rest();
                       root.leave_rest();
                     }),
            "");
  EXPECT_EQ(error_of(R"({"a": [{"x": 1, "typo": 2}], "b": 3})",
                     [](const JsonObject& root) {
                       root.array("a")[0].object().number("x", 0, 9);
                       root.leave_rest();
                     }),
            "t.json: a[0].typo: unknown key (expected x)");
}

TEST(JsonReader, OptionalKeysAndCommentsCountAsKnown) {
  auto load = [](const JsonObject& root) {
    root.comment("description");
    EXPECT_FALSE(root.has("offset"));
    EXPECT_EQ(root.number_or("gain", 0, 2, 1.0), 1.0);
    EXPECT_EQ(root.string_or("label", "none"), "none");
    EXPECT_TRUE(root.boolean_or("mirror", true));
    EXPECT_EQ(root.integer_or("segments", 1, 64, 24), 24);
  };
  EXPECT_EQ(error_of(R"({"description": "what this is"})", load), "");
  EXPECT_EQ(error_of("{}", load), "");
  EXPECT_EQ(error_of(R"({"description": 3})", load), "t.json: description: must be a string, not a number");
  EXPECT_EQ(error_of(R"({"descripton": "x"})", load),
            "t.json: descripton: unknown key (expected description, offset, gain, label, mirror, segments)");
}

TEST(JsonReader, MapsTakeAnyKeyInKeyOrderAndTheirValuesAreStillChecked) {
  const std::string text = R"({"weights": {"vl5": 0.5, "sacroiliac": 0.25, "{s}_hip": 0.25}})";
  std::vector<std::string> keys;
  read_json(text, "t.json", [&](const JsonObject& root) {
    for (const auto& [key, value] : root.object("weights").entries()) {
      keys.push_back(key);
      value.number(0, 1);
    }
  });
  EXPECT_EQ(keys, (std::vector<std::string>{"sacroiliac", "vl5", "{s}_hip"}));
  // A map of objects: the objects' own keys are checked.
  EXPECT_EQ(error_of(R"({"m": {"happy": {"w": 1}, "sad": {"w": 1, "x": 2}}})",
                     [](const JsonObject& root) {
                       for (const auto& [key, value] : root.object("m").entries())
                         value.object().number("w", 0, 1);
                     }),
            "t.json: m.sad.x: unknown key (expected w)");
}

TEST(JsonReader, KeysThatAreNotPlainNamesAreQuotedInPaths) {
  EXPECT_EQ(error_of(R"({"phonemes": {"3:": 1, "a\"b": {"c": 1}}})",
                     [](const JsonObject& root) {
                       for (const auto& [key, value] : root.object("phonemes").entries()) value.string();
                     }),
            "t.json: phonemes[\"3:\"]: must be a string, not a number");
  EXPECT_EQ(error_of(R"({"w": {"{s}_hip": 2}})",
                     [](const JsonObject& root) { root.object("w").number("{s}_hip", 0, 1); }),
            "t.json: w[\"{s}_hip\"]: must lie in [0, 1], not 2");
}

TEST(JsonReader, MissingValuesAndWrongTypesNameTheirPath) {
  auto load = [](const JsonObject& root) {
    const JsonObject s = root.object("swivel");
    s.number("a", 0, 10);
    s.integer("samples", 8, 720);
    s.numbers<3>("direction", -1, 1);
    s.string("name");
    s.boolean("on");
  };
  const std::string good =
      R"({"swivel": {"a": 1, "samples": 12, "direction": [0, 1, 0], "name": "n", "on": false}})";
  EXPECT_EQ(error_of(good, load), "");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return error_of(t, load);
  };
  EXPECT_EQ(with(R"("a": 1, )", ""), "t.json: swivel.a: missing");
  EXPECT_EQ(with(R"("samples")", R"("sampels")"),
            "t.json: swivel.samples: missing (is 'sampels' a misspelling?)");
  EXPECT_EQ(with(R"("samples")", R"("count")"), "t.json: swivel.samples: missing");
  EXPECT_EQ(with(R"("a": 1)", R"("a": "1")"), "t.json: swivel.a: must be a number, not a string");
  EXPECT_EQ(with(R"("a": 1)", R"("a": 11)"), "t.json: swivel.a: must lie in [0, 10], not 11");
  EXPECT_EQ(with(R"("a": 1)", R"("a": -0.001)"), "t.json: swivel.a: must lie in [0, 10], not -0.001");
  EXPECT_EQ(with(R"("samples": 12)", R"("samples": 12.5)"),
            "t.json: swivel.samples: must be an integer, not 12.5");
  EXPECT_EQ(with(R"("samples": 12)", R"("samples": 1e300)"),
            "t.json: swivel.samples: must lie in [8, 720], not 1e+300");
  EXPECT_EQ(with(R"("samples": 12)", R"("samples": 7)"),
            "t.json: swivel.samples: must lie in [8, 720], not 7");
  EXPECT_EQ(with("[0, 1, 0]", "[0, 1]"), "t.json: swivel.direction: must be an array of 3 numbers, not of 2");
  EXPECT_EQ(with("[0, 1, 0]", "[0, true, 0]"), "t.json: swivel.direction[1]: must be a number, not true");
  EXPECT_EQ(with("[0, 1, 0]", "[0, 2, 0]"), "t.json: swivel.direction[1]: must lie in [-1, 1], not 2");
  EXPECT_EQ(with("[0, 1, 0]", "{}"),
            "t.json: swivel.direction: must be an array of 3 numbers, not an object");
  EXPECT_EQ(with(R"("name": "n")", R"("name": null)"), "t.json: swivel.name: must be a string, not null");
  EXPECT_EQ(with(R"("on": false)", R"("on": 0)"), "t.json: swivel.on: must be true or false, not a number");
  EXPECT_EQ(error_of(R"({"swivel": []})", load), "t.json: swivel: must be an object, not an array");
  EXPECT_EQ(error_of(R"({"a": {"b": 1}})", [](const JsonObject& root) { root.array("a"); }),
            "t.json: a: must be an array, not an object");
}

TEST(JsonReader, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_THAT(error_of("{\n  \"a\": 1,\n  \"b\": tru\n}"), HasSubstr("t.json:3:11: invalid JSON: "));
  EXPECT_THAT(error_of("{\n  \"a\": 1,\n}"), HasSubstr("t.json:3:1: invalid JSON: "));
  // Columns count characters, not bytes.
  EXPECT_THAT(error_of("{\"\xc3\xa4\xc3\xa4\": x}"), HasSubstr("t.json:1:8: invalid JSON: "));
  EXPECT_THAT(error_of(""), HasSubstr("t.json:1:1: invalid JSON: "));
  EXPECT_THAT(error_of("{"), HasSubstr("t.json:1:2: invalid JSON: "));
  EXPECT_THAT(error_of("{} {}"), HasSubstr("t.json:1:4: invalid JSON: "));
  EXPECT_THAT(error_of("{\"a\": \"\xff\"}"), HasSubstr("t.json:1:8: invalid JSON: "));
  // The message echoes the bytes read, but never as invalid UTF-8.
  EXPECT_THAT(error_of("{\"a\": \"\xff\"}"), HasSubstr("\\xff"));
  EXPECT_EQ(error_of("{\"a\": \"\xff\"}").find('\xff'), std::string::npos);
  EXPECT_THAT(error_of(R"({"a": 1e400})"), HasSubstr("t.json:1:"));
  EXPECT_THAT(error_of(R"({"a": NaN})"), HasSubstr("t.json:1:7: invalid JSON: "));
  // nlohmann's own prefix is not repeated.
  EXPECT_THAT(error_of("{"), ::testing::Not(HasSubstr("json.exception")));
}

TEST(JsonReader, RefusesDuplicateKeysDeepNestingAndOtherTopLevels) {
  EXPECT_EQ(error_of(R"({"a": {"b": 1, "c": 2, "b": 3}})"), "t.json: a.b: duplicate key");
  EXPECT_EQ(error_of(R"({"a": [{"x": 1, "x": 1}]})"), "t.json: a[0].x: duplicate key");
  EXPECT_EQ(error_of("[]"), "t.json: the top level must be an object, not an array");
  EXPECT_EQ(error_of("3"), "t.json: the top level must be an object, not a number");
  std::string deep = "{\"a\": " + std::string(64, '[') + std::string(64, ']') + "}";
  EXPECT_THAT(error_of(deep), HasSubstr("nested deeper than 64 levels"));
  // Far deeper than any stack would take: refused, not a crash.
  std::string abyss = "{\"a\": " + std::string(1'000'000, '[');
  EXPECT_THAT(error_of(abyss), HasSubstr("t.json: a[0][0]"));
  std::string fine = "{\"a\": " + std::string(62, '[') + std::string(62, ']') + "}";
  EXPECT_EQ(error_of(fine, [](const JsonObject& root) { root.at("a"); }), "");
}

TEST(JsonReader, RefusesFilesLargerThanAnyDataFile) {
  EXPECT_THAT(error_of("{\"a\": \"" + std::string(5 << 20, 'x') + "\"}"),
              HasSubstr("more than a data file may hold"));
  std::string many = "{\"a\": [0";
  for (int i = 0; i < 300'000; ++i) many += ",0";
  EXPECT_THAT(error_of(many + "]}"), HasSubstr("t.json: more than 262144 values"));
  std::string enough = "{\"a\": [0";
  for (int i = 0; i < 10'000; ++i) enough += ",0";
  EXPECT_EQ(
      error_of(enough + "]}", [](const JsonObject& root) { EXPECT_EQ(root.array("a").size(), 10'001u); }),
      "");
}

TEST(JsonReader, ValuesOfTheLoaderAreExactlyTheWrittenNumbers) {
  read_json(R"({"a": 0.1, "b": 1e-7, "c": -12345678901, "d": 0.30000000000000004, "e": 2})", "t.json",
            [](const JsonObject& root) {
              EXPECT_EQ(root.number("a", -1, 1), 0.1);
              EXPECT_EQ(root.number("b", -1, 1), 1e-7);
              EXPECT_EQ(root.number("c", -1e11, 0), -12345678901.0);
              EXPECT_EQ(root.number("d", -1, 1), 0.1 + 0.2);
              EXPECT_EQ(root.integer("e", 0, 2), 2);
            });
}

}  // namespace
}  // namespace coverbal::data
