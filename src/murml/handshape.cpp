#include "murml/handshape.h"

#include <algorithm>

#include "common/json_reader.h"
#include "murml/text.h"

namespace coverbal::murml {
namespace {

using data::JsonObject;
using data::JsonValue;

constexpr double kMaxDegrees = 360.0;

bool set_error(HandShapeError* error, std::size_t offset, std::string message) {
  if (error != nullptr) *error = {offset, std::move(message)};
  return false;
}

template <std::size_t N>
std::array<float, N> floats(const JsonValue& v, double lo, double hi) {
  const auto x = v.numbers<N>(lo, hi);
  std::array<float, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<float>(x[i]);
  return out;
}

// Exactly three names.
std::array<std::string, 3> three_names(const JsonValue& v) {
  const auto names = v.strings();
  if (names.size() != 3) v.fail("must name 3 joints");
  return {names[0], names[1], names[2]};
}

}  // namespace

HandShapeTable HandShapeTable::from_json(std::string_view text) {
  return data::read_json(text, "murml/handshapes.json", [](const JsonObject& j) {
    HandShapeTable t;
    t.description_ = j.string_or("description", "");
    t.axes_description_ = j.string_or("axes_description", "");
    t.thumb_description_ = j.string_or("thumb_description", "");
    t.all_ = j.string("all_fingers");
    t.flex_axis_ = floats<3>(j.at("flex_axis"), -1.0, 1.0);
    t.thumb_joints_ = three_names(j.at("thumb_joints"));

    const data::JsonArray fingers = j.array("fingers");
    j.each_object("fingers", [&](const JsonObject& f) {
      FingerDef d;
      d.name = f.string("name");
      d.selector = f.string("selector");
      d.number = f.integer("number", 0, 9);
      d.joints = three_names(f.at("joints"));
      d.spread_axis = floats<3>(f.at("spread_axis"), -1.0, 1.0);
      d.abduction = static_cast<float>(f.number("abduction", -kMaxDegrees, kMaxDegrees));
      t.fingers_.push_back(std::move(d));
    });
    if (t.fingers_.size() != kFingerCount) fingers.fail("expected 4 fingers");

    j.each_object("openings", [&](const JsonObject& o) {
      Opening d{o.string("name"), 0.0f, o.string_or("description", "")};
      d.value = static_cast<float>(o.number("value", 0.0, 1.0));
      t.openings_.push_back(std::move(d));
    });
    j.each_object("finger_forms", [&](const JsonObject& f) {
      FingerForm d;
      d.name = f.string("name");
      d.flex = floats<3>(f.at("flex"), -kMaxDegrees, kMaxDegrees);
      d.opening = f.string_or("opening", "");
      d.description = f.string_or("description", "");
      if (const auto spellings = f.find("spellings")) d.spellings = spellings->strings();
      f.finish();
      if (!d.opening.empty() && t.find_opening(d.opening) == nullptr) {
        f.at("opening").fail("unknown opening '" + d.opening + "'");
      }
      t.forms_.push_back(std::move(d));
    });
    j.each_object("spread_modifiers", [&](const JsonObject& s) {
      SpreadModifier d{s.string("name"), s.boolean("abduct"), s.string_or("description", "")};
      t.spreads_.push_back(std::move(d));
    });
    j.each_object("thumb_forms", [&](const JsonObject& th) {
      ThumbForm d;
      d.name = th.string("name");
      d.modifier = th.boolean("modifier");
      d.closed = floats<kThumbAngleCount>(th.at("closed"), -kMaxDegrees, kMaxDegrees);
      if (const auto open = th.find("open"))
        d.open = floats<kThumbAngleCount>(*open, -kMaxDegrees, kMaxDegrees);
      d.opening = th.string_or("opening", "");
      d.description = th.string_or("description", "");
      th.finish();
      if (!d.opening.empty() && t.find_opening(d.opening) == nullptr) {
        th.at("opening").fail("unknown opening '" + d.opening + "'");
      }
      t.thumbs_.push_back(std::move(d));
    });
    if (t.find_form("str") < 0) j.at("finger_forms").fail("the straight form 'str' is required");
    if (t.find_thumb("ThNorm", true) < 0) j.at("thumb_forms").fail("the relaxed thumb 'ThNorm' is required");

    j.each_object("shapes", [&](const JsonObject& s) {
      ShapeDef d;
      d.name = s.string("name");
      d.klass = s.string("class");
      const JsonValue modifiers = s.at("modifiers");
      d.modifiers = modifiers.strings();
      const JsonValue thumb_value = s.at("thumb");
      d.thumb = thumb_value.string();
      d.thumb_opening = s.string_or("thumb_opening", "");
      d.description = s.string_or("description", "");
      s.finish();
      if (t.find_shape(d.name) != nullptr) s.at("name").fail("shape '" + d.name + "' is defined twice");
      // A shape starts from straight, closed fingers and a relaxed thumb, then takes its own modifiers.
      for (auto& f : d.config.fingers) f = {t.find_form("str"), 1.0f, false};
      for (std::size_t m = 0; m < d.modifiers.size(); ++m) {
        HandShapeError e;
        if (!t.apply_modifier(d.modifiers[m], 0, d.config, &e)) {
          modifiers.array()[m].fail("modifier '" + d.modifiers[m] + "': " + e.message);
        }
      }
      const int thumb = t.find_thumb(d.thumb, false);
      if (thumb < 0) thumb_value.fail("unknown thumb form '" + d.thumb + "'");
      const std::string opening = d.thumb_opening.empty() ? t.thumbs_[thumb].opening : d.thumb_opening;
      const Opening* o = opening.empty() ? nullptr : t.find_opening(opening);
      if (!opening.empty() && o == nullptr) {
        (d.thumb_opening.empty() ? thumb_value : s.at("thumb_opening"))
            .fail("unknown thumb opening '" + opening + "'");
      }
      d.config.thumb = {thumb, o != nullptr ? o->value : 1.0f};
      t.shapes_.push_back(std::move(d));
    });
    return t;
  });
}

const ShapeDef* HandShapeTable::find_shape(std::string_view name) const {
  for (const auto& s : shapes_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

int HandShapeTable::find_form(std::string_view name) const {
  for (std::size_t i = 0; i < forms_.size(); ++i) {
    if (forms_[i].name == name) return static_cast<int>(i);
    for (const auto& s : forms_[i].spellings) {
      if (s == name) return static_cast<int>(i);
    }
  }
  return -1;
}

int HandShapeTable::find_thumb(std::string_view name, bool modifiers_only) const {
  for (std::size_t i = 0; i < thumbs_.size(); ++i) {
    if (thumbs_[i].name == name && (thumbs_[i].modifier || !modifiers_only)) return static_cast<int>(i);
  }
  return -1;
}

const Opening* HandShapeTable::find_opening(std::string_view name) const {
  for (const auto& o : openings_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

std::vector<std::string> HandShapeTable::modifier_names() const {
  std::vector<std::string> names;
  for (const auto& f : forms_) names.push_back("FB" + f.name);
  for (const auto& s : spreads_) names.push_back(s.name);
  for (const auto& th : thumbs_) {
    if (th.modifier) names.push_back(th.name);
  }
  return names;
}

// Applies one modifier (the text inside a pair of parentheses; `offset` locates it for errors).
bool HandShapeTable::apply_modifier(std::string_view inner, std::size_t offset, HandConfig& config,
                                    HandShapeError* error) const {
  const auto words = split_words(inner);
  if (words.empty()) return set_error(error, offset, "empty modifier '()'");
  const std::string_view head = words[0].text;
  const auto at = [&](std::size_t w) { return offset + words[w].offset; };

  std::vector<std::string> selector_names{all_};
  for (const auto& f : fingers_) selector_names.push_back(f.selector);
  std::vector<std::string> opening_names;
  for (const auto& o : openings_) opening_names.push_back(o.name);

  // Thumb forms: (ThCpart o).
  if (const int thumb = find_thumb(head, true); thumb >= 0) {
    float opening = 1.0f;
    const std::string& fallback = thumbs_[thumb].opening;
    if (!fallback.empty()) opening = find_opening(fallback)->value;
    if (words.size() > 2) return set_error(error, at(2), "a thumb form takes at most an opening");
    if (words.size() == 2) {
      const Opening* o = find_opening(words[1].text);
      if (o == nullptr) {
        return set_error(
            error, at(1),
            "unknown opening '" + std::string(words[1].text) + "' (expected " +
                alternatives(std::vector<std::string_view>(opening_names.begin(), opening_names.end())) +
                ")" + suggest(words[1].text, opening_names));
      }
      opening = o->value;
    }
    config.thumb = {thumb, opening};
    return true;
  }

  // Finger forms: (FBround all o), (FB2angle), and spreading: (FAbd p m).
  int form = -1;
  const SpreadModifier* spread = nullptr;
  int numbered = -1;  // finger given by number (FB2angle)
  for (const auto& s : spreads_) {
    if (s.name == head) spread = &s;
  }
  if (spread == nullptr && head.size() > 2 && head.substr(0, 2) == "FB") {
    std::string_view rest = head.substr(2);
    if (!rest.empty() && rest[0] >= '0' && rest[0] <= '9') {
      for (std::size_t f = 0; f < fingers_.size(); ++f) {
        if (fingers_[f].number == rest[0] - '0') numbered = static_cast<int>(f);
      }
      if (numbered < 0)
        return set_error(error, offset,
                         "no finger numbered " + std::string(1, rest[0]) + " (2 index .. 5 little finger)");
      rest.remove_prefix(1);
    }
    form = find_form(rest);
  }
  if (form < 0 && spread == nullptr) {
    const auto names = modifier_names();
    return set_error(error, at(0),
                     "unknown hand shape modifier '" + std::string(head) + "'" + suggest(head, names));
  }

  std::array<bool, kFingerCount> selected{};
  bool any = false;
  float opening = -1.0f;
  for (std::size_t w = 1; w < words.size(); ++w) {
    const std::string_view word = words[w].text;
    if (word == all_) {
      selected.fill(true);
      any = true;
      continue;
    }
    bool finger = false;
    for (std::size_t f = 0; f < fingers_.size(); ++f) {
      if (fingers_[f].selector == word) {
        selected[f] = true;
        finger = true;
      }
    }
    if (finger) {
      any = true;
      continue;
    }
    const Opening* o = find_opening(word);
    if (o != nullptr && form >= 0 && w + 1 == words.size()) {
      opening = o->value;
      continue;
    }
    std::vector<std::string> expected = selector_names;
    if (form >= 0) expected.insert(expected.end(), opening_names.begin(), opening_names.end());
    return set_error(error, at(w),
                     "unknown finger or opening '" + std::string(word) + "' in (" + std::string(trim(inner)) +
                         ") (fingers: " + all_ + ", p index, m middle, r ring, l little" +
                         (form >= 0 ? "; openings: c, no, o, wo" : "") + ")" + suggest(word, expected));
  }
  if (numbered >= 0) {
    if (any) return set_error(error, at(1), "'" + std::string(head) + "' names its finger already");
    selected[numbered] = true;
    any = true;
  }
  if (!any) {
    if (spread != nullptr) {
      selected.fill(true);  // (FAbd) alone spreads the whole hand
    } else {
      return set_error(error, at(0),
                       "'" + std::string(head) + "' needs the fingers it bends (" + all_ + ", p, m, r, l)");
    }
  }
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    if (!selected[f]) continue;
    if (spread != nullptr) {
      config.fingers[f].abducted = spread->abduct;
    } else {
      const std::string& fallback = forms_[form].opening;
      const float value =
          opening >= 0.0f ? opening : (fallback.empty() ? 1.0f : find_opening(fallback)->value);
      config.fingers[f].form = form;
      config.fingers[f].opening = value;
    }
  }
  return true;
}

std::optional<HandConfig> HandShapeTable::parse(std::string_view text, HandShapeError* error) const {
  std::size_t i = 0;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (i < text.size() && space(text[i])) ++i;
  const std::size_t name_start = i;
  while (i < text.size() && !space(text[i]) && text[i] != '(' && text[i] != ')') ++i;
  const std::string_view name = text.substr(name_start, i - name_start);
  if (name.empty()) {
    set_error(error, name_start, "expected a hand shape name (BSflat, ASL5, ...)");
    return std::nullopt;
  }
  const ShapeDef* shape = find_shape(name);
  if (shape == nullptr) {
    std::vector<std::string> names;
    for (const auto& s : shapes_) names.push_back(s.name);
    set_error(error, name_start, "unknown hand shape '" + std::string(name) + "'" + suggest(name, names));
    return std::nullopt;
  }
  HandConfig config = shape->config;
  while (true) {
    while (i < text.size() && space(text[i])) ++i;
    if (i >= text.size()) break;
    if (text[i] != '(') {
      set_error(error, i, "expected '(' starting a modifier after '" + std::string(name) + "'");
      return std::nullopt;
    }
    const std::size_t close = text.find_first_of("()", i + 1);
    if (close == std::string_view::npos || text[close] == '(') {
      set_error(error, i, "unclosed '(' in hand shape");
      return std::nullopt;
    }
    if (!apply_modifier(text.substr(i + 1, close - i - 1), i + 1, config, error)) return std::nullopt;
    i = close + 1;
  }
  return config;
}

}  // namespace coverbal::murml
