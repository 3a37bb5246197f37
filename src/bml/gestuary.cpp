#include "bml/gestuary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/embedded_data.h"
#include "common/error.h"
#include "murml/reader.h"
#include "murml/text.h"

namespace coverbal::bml {
namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

constexpr std::string_view kModes[] = {"RIGHT_HAND", "LEFT_HAND", "BOTH_HANDS"};

std::string located(const spec::SourceLocation& where, const std::string& message) {
  return spec::to_string(spec::Diagnostic{spec::Severity::kError, where, message});
}

std::string swap_suffix(std::string_view token) {
  // LocCenterRRight <-> LocCenterLLeft first, then LocCenterRight <-> LocCenterLeft.
  const std::pair<std::string_view, std::string_view> kSwaps[] = {
      {"RRight", "LLeft"}, {"LLeft", "RRight"}, {"Right", "Left"}, {"Left", "Right"}};
  for (const auto& [from, to] : kSwaps) {
    if (token.ends_with(from))
      return std::string(token.substr(0, token.size() - from.size())) + std::string(to);
  }
  return std::string(token);
}

std::string swap_letters(std::string_view token, std::size_t prefix) {
  std::string out(token);
  for (std::size_t i = prefix; i < out.size(); ++i) {
    if (out[i] == 'L') {
      out[i] = 'R';
    } else if (out[i] == 'R') {
      out[i] = 'L';
    }
  }
  return out;
}

// A value of a location or direction mirrored at the sagittal plane, token by token.
std::string mirror_value(std::string_view value) {
  const auto words = murml::split_words(value);
  std::vector<double> numbers;
  for (const auto& w : words) {
    double d = 0.0;
    if (!murml::parse_number(w.text, d)) break;
    numbers.push_back(d);
  }
  if (!words.empty() && numbers.size() == words.size() && (numbers.size() == 3 || numbers.size() == 6)) {
    std::ostringstream out;
    for (std::size_t i = 0; i < numbers.size(); ++i) {
      const double v = (i % 3 == 0) ? -numbers[i] : numbers[i];
      out << (i > 0 ? " " : "") << number_text(v == 0.0 ? 0.0 : v);
    }
    return out.str();
  }
  std::string out;
  for (const auto& w : words) {
    const std::string_view t = w.text;
    std::string m(t);
    if (t == "LeftC" || t == "RightC" || t == "LeftS" || t == "RightS") {
      m = t.starts_with("Left") ? "Right" + std::string(t.substr(4)) : "Left" + std::string(t.substr(5));
    } else if (t.starts_with("Loc")) {
      m = swap_suffix(t);
    } else if (t.starts_with("Palm")) {
      m = swap_letters(t, 4);
    } else if (t.starts_with("Dir")) {
      m = swap_letters(t, 3);
    }
    out += (out.empty() ? "" : " ") + m;
  }
  return out;
}

spec::Scope mirror_scope(spec::Scope s) {
  if (s == spec::Scope::kRightArm) return spec::Scope::kLeftArm;
  if (s == spec::Scope::kLeftArm) return spec::Scope::kRightArm;
  return s;
}

std::string mirror_posture_name(std::string_view name) {
  const std::pair<std::string_view, std::string_view> kPrefixes[] = {
      {"r_", "l_"}, {"l_", "r_"}, {"rh_", "lh_"}, {"lh_", "rh_"}, {"re_", "le_"}, {"le_", "re_"}};
  for (const auto& [from, to] : kPrefixes) {
    if (name.starts_with(from)) return std::string(to) + std::string(name.substr(from.size()));
  }
  const std::pair<std::string_view, std::string_view> kSides[] = {{"LINKS", "RECHTS"}, {"RECHTS", "LINKS"}};
  for (const auto& [from, to] : kSides) {
    if (const auto at = name.find(from); at != std::string_view::npos) {
      return std::string(name.substr(0, at)) + std::string(to) + std::string(name.substr(at + from.size()));
    }
  }
  return std::string(name);
}

bool is_face_control(std::string_view name) {
  return name.starts_with("MUSCLE_") || name.starts_with("Body_");
}

// The stroke part of a two-handed template for one hand: the dominant (right) arm's constraints.
spec::Constraint right_part(const spec::Constraint& root) {
  if (root.kind != spec::NodeKind::kSymmetrical) return root;
  if (root.children.size() == 1) return root.children.front();
  spec::Constraint p;
  p.kind = spec::NodeKind::kParallel;
  p.where = root.where;
  p.children = root.children;
  return p;
}

bool is_head_slot(spec::Slot s) { return s == spec::Slot::kNeck || s == spec::Slot::kGazeDirection; }

template <class F>
void each_node(spec::Constraint& c, const F& f) {
  f(c);
  for (auto& child : c.children) each_node(child, f);
}

template <class F>
void each_node(const spec::Constraint& c, const F& f) {
  f(c);
  for (const auto& child : c.children) each_node(child, f);
}

bool numeric_vector(std::string_view value, double v[3]) {
  const auto words = murml::split_words(value);
  if (words.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!murml::parse_number(words[static_cast<std::size_t>(i)].text, v[i])) return false;
  }
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && v[2] > 0.0;
}

// A gaze direction whose angle from straight ahead (+z) is scaled by `amount`, about the same axis.
std::string scale_direction(std::string_view value, double amount) {
  double v[3];
  if (amount == 1.0 || !numeric_vector(value, v)) return std::string(value);
  const double lateral = std::hypot(v[0], v[1]);
  const double angle = std::atan2(lateral, v[2]) * amount;
  if (lateral < 1e-12) return "0 0 1";
  const double s = std::sin(angle) / lateral, c = std::cos(angle);
  const auto clean = [](double x) { return std::abs(x) < 1e-9 ? 0.0 : x; };
  return number_text(clean(v[0] * s)) + " " + number_text(clean(v[1] * s)) + " " + number_text(clean(c));
}

std::string summary(const spec::Constraint& root) {
  std::vector<std::string> parts;
  std::string prefix;
  const spec::Constraint* body = &root;
  if (root.kind == spec::NodeKind::kSymmetrical) {
    prefix = "both hands (" + std::string(spec::to_string(root.symmetry)) + "): ";
  }
  each_node(*body, [&](const spec::Constraint& c) {
    if (c.kind == spec::NodeKind::kStatic) {
      parts.push_back(std::string(spec::to_string(c.slot)) + " `" + c.value + "`");
    } else if (c.kind == spec::NodeKind::kDynamic && c.keyframing) {
      std::vector<std::string> controls;
      double peak = 0.0;
      for (const auto& ph : c.keyframing->phases) {
        for (const auto& f : ph.frames) {
          for (const auto& e : f.posture) {
            if (std::find(controls.begin(), controls.end(), e.name) == controls.end())
              controls.push_back(e.name);
            for (double v : e.values) peak = std::max(peak, std::abs(v));
          }
        }
      }
      std::string s = "keyframes of ";
      for (std::size_t i = 0; i < controls.size(); ++i) s += (i > 0 ? ", `" : "`") + controls[i] + "`";
      parts.push_back(s + " (at most " + number_text(peak) + ")");
    } else if (c.kind == spec::NodeKind::kDynamic) {
      std::string s = std::string(spec::to_string(c.slot)) + " ";
      bool first = true;
      for (const auto& e : c.elements) {
        for (const auto& v : e.values) {
          if (v.type != spec::ValueType::kStart && v.type != spec::ValueType::kEnd) continue;
          s += (first ? "`" : " → `") + v.name + "`";
          first = false;
        }
      }
      parts.push_back(s);
    }
  });
  std::string out = prefix;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i > 0 ? "; " : "") + parts[i];
  return out;
}

}  // namespace

std::string_view to_string(LexemeKind kind) {
  switch (kind) {
    case LexemeKind::kGesture:
      return "gesture";
    case LexemeKind::kHead:
      return "head";
    case LexemeKind::kFace:
      return "faceLexeme";
  }
  return "";
}

std::string_view to_string(HandMode mode) { return kModes[static_cast<int>(mode)]; }

spec::Constraint mirrored(const spec::Constraint& c) {
  spec::Constraint m = c;
  each_node(m, [](spec::Constraint& n) {
    n.scope = mirror_scope(n.scope);
    if (n.kind == spec::NodeKind::kSymmetrical) {
      n.dominant = n.dominant == spec::Arm::kRight ? spec::Arm::kLeft : spec::Arm::kRight;
      if (!n.center.empty()) n.center[0] = -n.center[0];
      if (n.center.size() > 3) n.center[3] = -n.center[3];
    }
    if (n.kind == spec::NodeKind::kStatic && n.slot != spec::Slot::kHandShape)
      n.value = mirror_value(n.value);
    for (auto& e : n.elements) {
      e.scope = mirror_scope(e.scope);
      if (n.slot == spec::Slot::kHandShape) continue;
      for (auto& v : e.values) {
        switch (v.type) {
          case spec::ValueType::kStart:
          case spec::ValueType::kEnd:
          case spec::ValueType::kVia:
          case spec::ValueType::kDirection:
          case spec::ValueType::kNormal:
          case spec::ValueType::kShape:
            v.name = mirror_value(v.name);
            break;
          default:
            break;
        }
      }
    }
    if (n.keyframing) {
      n.keyframing->scope = mirror_scope(n.keyframing->scope);
      for (auto& ph : n.keyframing->phases) {
        for (auto& f : ph.frames) {
          for (auto& e : f.posture) {
            const bool face = is_face_control(e.name);
            e.name = mirror_posture_name(e.name);
            // A local rotation mirrored at the sagittal plane keeps its turn about x and negates those about
            // y and z (the resolver's (w, x, -y, -z)); every posture frame has a1 and a3 about y or z.
            if (!face && e.values.size() >= 1) e.values[0] = -e.values[0];
            if (!face && e.values.size() >= 3) e.values[2] = -e.values[2];
          }
        }
      }
    }
  });
  return m;
}

Gestuary Gestuary::from_xml(std::string_view text, std::string_view file,
                            const murml::Vocabulary& vocabulary) {
  const murml::ReadResult read = murml::parse(text, file, vocabulary);
  for (const auto& d : read.diagnostics) {
    if (d.severity == spec::Severity::kError) throw Error(spec::to_string(d));
  }
  if (read.utterance.kind != spec::DocumentKind::kLexicon) {
    throw Error(std::string(file) + ":1:1: error: a gestuary is a gesture lexicon: expected <gestures>");
  }
  Gestuary g;
  for (const spec::Gesture& t : read.utterance.gestures) {
    if (t.id.empty()) throw Error(located(t.where, "a gestuary <gesture> needs an id: its lexeme"));
    Lexeme l;
    l.name = t.id;
    l.form = t;
    switch (t.scope) {
      case spec::Scope::kHand:
        l.kind = LexemeKind::kGesture;
        break;
      case spec::Scope::kHead:
        l.kind = LexemeKind::kHead;
        break;
      case spec::Scope::kFace:
        l.kind = LexemeKind::kFace;
        break;
      default:
        throw Error(located(t.where, "gestuary lexeme '" + t.id +
                                         "' needs scope hand, head or face: the BML behaviour it serves"));
    }
    if (g.find(l.kind, l.name) != nullptr) {
      throw Error(located(
          t.where, "lexeme '" + t.id + "' is defined twice for <" + std::string(to_string(l.kind)) + ">"));
    }
    if (l.kind == LexemeKind::kGesture && t.constraints->kind == spec::NodeKind::kSymmetrical) {
      l.default_mode = HandMode::kBothHands;
      if (t.constraints->dominant != spec::Arm::kRight) {
        throw Error(
            located(t.constraints->where, "a two-handed lexeme is written with dominant=\"right_arm\""));
      }
    }
    if (l.kind == LexemeKind::kHead) {
      int movements = 0;
      std::optional<spec::SourceLocation> bad;
      each_node(*t.constraints, [&](const spec::Constraint& c) {
        if (c.kind != spec::NodeKind::kDynamic || !is_head_slot(c.slot) || c.keyframing) return;
        ++movements;
        for (const auto& e : c.elements) {
          for (const auto& v : e.values) {
            double d[3];
            if (!numeric_vector(v.name, d) && !bad) bad = v.name_where;
          }
        }
      });
      if (movements == 0) {
        throw Error(located(t.where, "head lexeme '" + t.id +
                                         "' needs a dynamic Neck or GazeDirection movement (its stroke)"));
      }
      if (bad)
        throw Error(located(*bad, "a head lexeme's directions are numbers x y z with z > 0 (forward)"));
    }
    g.lexemes_.push_back(std::move(l));
  }
  if (g.lexemes_.empty()) throw Error(std::string(file) + ":1:1: error: the gestuary has no <gesture>");
  return g;
}

Gestuary Gestuary::builtin(const murml::Vocabulary& vocabulary) {
  return from_xml(data::file(kGestuaryPath), kGestuaryPath, vocabulary);
}

const Lexeme* Gestuary::find(LexemeKind kind, std::string_view name) const {
  for (const Lexeme& l : lexemes_) {
    if (l.kind == kind && l.name == name) return &l;
  }
  return nullptr;
}

std::vector<std::string> Gestuary::names(LexemeKind kind) const {
  std::vector<std::string> out;
  for (const Lexeme& l : lexemes_) {
    if (l.kind == kind) out.push_back(l.name);
  }
  return out;
}

Instance Gestuary::instantiate(const Behavior& behavior) const {
  Instance out;
  const auto warn = [&](const spec::SourceLocation& where, std::string message) {
    out.diagnostics.push_back({spec::Severity::kWarning, where, std::move(message)});
  };
  LexemeKind kind = LexemeKind::kGesture;
  switch (behavior.kind) {
    case BehaviorKind::kGesture:
      kind = LexemeKind::kGesture;
      break;
    case BehaviorKind::kHead:
      kind = LexemeKind::kHead;
      break;
    case BehaviorKind::kFaceLexeme:
    case BehaviorKind::kFaceShift:
      kind = LexemeKind::kFace;
      break;
    default:
      warn(behavior.where,
           "<" + std::string(bml::to_string(behavior.kind)) + "> has no lexemes in the gestuary");
      return out;
  }
  const std::string element = "<" + std::string(bml::to_string(behavior.kind)) + ">";
  const Attribute* lexeme = behavior.attribute("lexeme");
  const std::vector<std::string> known = names(kind);
  std::string listing;
  for (std::size_t i = 0; i < known.size(); ++i) listing += (i > 0 ? ", " : "") + known[i];
  if (lexeme == nullptr) {
    warn(behavior.where, element + " '" + behavior.id + "' has no lexeme: expected one of " + listing);
    return out;
  }
  const Lexeme* l = find(kind, lexeme->value);
  if (l == nullptr) {
    warn(lexeme->where, "unknown " + element + " lexeme '" + lexeme->value + "'" +
                            murml::suggest(lexeme->value, known) + ": the gestuary has " + listing);
    return out;
  }

  spec::Gesture g = l->form;
  g.id = behavior.id;
  g.behavior_id = behavior.id;
  g.form = spec::GestureForm::kBml;
  g.affiliate.reset();
  g.timing.reset();
  g.where = behavior.where;

  const auto number_attribute = [&](std::string_view name, double low, double high, double fallback,
                                    bool whole) {
    const Attribute* a = behavior.attribute(name);
    if (a == nullptr) return fallback;
    double v = 0.0;
    if (!murml::parse_number(murml::trim(a->value), v) || !std::isfinite(v) ||
        (whole && v != std::floor(v))) {
      warn(a->where, element + " " + std::string(name) + " '" + a->value + "' is not " +
                         (whole ? "a whole number" : "a number") + ": " + number_text(fallback) + " is used");
      return fallback;
    }
    if (v < low || v > high) {
      const double c = std::clamp(v, low, high);
      warn(a->where, element + " " + std::string(name) + " " + number_text(v) + " is outside " +
                         number_text(low) + ".." + number_text(high) + ": " + number_text(c) + " is used");
      return c;
    }
    return v;
  };

  if (kind == LexemeKind::kGesture) {
    HandMode mode = l->default_mode;
    if (const Attribute* a = behavior.attribute("mode")) {
      const auto it = std::find(std::begin(kModes), std::end(kModes), a->value);
      if (it == std::end(kModes)) {
        warn(a->where, "unknown " + element + " mode '" + a->value + "'" + murml::suggest(a->value, kModes) +
                           ": expected " + murml::alternatives(kModes) + "; " + std::string(to_string(mode)) +
                           " is used");
      } else {
        mode = static_cast<HandMode>(it - std::begin(kModes));
      }
    }
    const spec::Constraint right = right_part(*g.constraints);
    switch (mode) {
      case HandMode::kRightHand:
        g.constraints = right;
        g.constraints->scope = spec::Scope::kRightArm;
        break;
      case HandMode::kLeftHand:
        g.constraints = mirrored(right);
        g.constraints->scope = spec::Scope::kLeftArm;
        break;
      case HandMode::kBothHands:
        if (g.constraints->kind != spec::NodeKind::kSymmetrical) {
          spec::Constraint sym;
          sym.kind = spec::NodeKind::kSymmetrical;
          sym.dominant = spec::Arm::kRight;
          sym.symmetry = spec::Symmetry::kSymMS;
          sym.where = g.constraints->where;
          sym.children.push_back(right);
          g.constraints = std::move(sym);
        }
        break;
    }
  } else if (kind == LexemeKind::kHead) {
    const int repetition =
        static_cast<int>(number_attribute("repetition", 1.0, kMaxRepetition, 1.0, /*whole=*/true));
    const double amount = number_attribute("amount", 0.0, 1.0, kDefaultAmount, false);
    each_node(*g.constraints, [&](spec::Constraint& c) {
      if (!is_head_slot(c.slot)) return;
      if (c.kind == spec::NodeKind::kStatic) c.value = scale_direction(c.value, amount);
      if (c.kind != spec::NodeKind::kDynamic || c.keyframing) return;
      for (auto& e : c.elements) {
        for (auto& v : e.values) v.name = scale_direction(v.name, amount);
      }
      // The stroke again from where it ended (its start is where the first ended: straight ahead).
      const std::vector<spec::DynamicElement> stroke = c.elements;
      for (int r = 1; r < repetition; ++r) {
        for (spec::DynamicElement e : stroke) {
          std::erase_if(e.values, [](const spec::Value& v) { return v.type == spec::ValueType::kStart; });
          c.elements.push_back(std::move(e));
        }
      }
    });
  } else {
    const double amount = number_attribute("amount", 0.0, 1.0, kDefaultAmount, false);
    each_node(*g.constraints, [&](spec::Constraint& c) {
      if (!c.keyframing) return;
      for (auto& ph : c.keyframing->phases) {
        for (auto& f : ph.frames) {
          for (auto& e : f.posture) {
            for (double& v : e.values) v *= amount;
          }
        }
      }
    });
  }
  out.gesture = std::move(g);
  return out;
}

std::string Gestuary::markdown() const {
  std::ostringstream md;
  md << "| lexeme | BML | parameters | function | form (right hand as written) |\n";
  md << "| --- | --- | --- | --- | --- |\n";
  for (const Lexeme& l : lexemes_) {
    md << "| `" << l.name << "` | `<" << to_string(l.kind) << ">` | ";
    switch (l.kind) {
      case LexemeKind::kGesture:
        md << "mode (default " << to_string(l.default_mode) << ")";
        break;
      case LexemeKind::kHead:
        md << "repetition 1.." << kMaxRepetition << " (default 1), amount 0..1 (default 1)";
        break;
      case LexemeKind::kFace:
        md << "amount 0..1 (default 1)";
        break;
    }
    md << " | ";
    for (std::size_t i = 0; i < l.form.functions.size(); ++i)
      md << (i > 0 ? ", " : "") << l.form.functions[i];
    if (l.form.functions.empty()) md << "—";
    md << " | " << (l.form.point_stroke ? "pointing stroke; " : "") << summary(*l.form.constraints) << " |\n";
  }
  return md.str();
}

}  // namespace coverbal::bml
