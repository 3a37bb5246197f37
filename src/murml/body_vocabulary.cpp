#include "murml/body_vocabulary.h"

#include <cmath>

#include "common/error.h"
#include "murml/text.h"

namespace coverbal::murml {
namespace {

using body::kDegToRad;
using body::Quat;
using body::Vec3;

Vec3 vec(const std::array<float, 3>& a) { return Vec3(a[0], a[1], a[2]); }

// The sagittal mirror image of a rotation (x -> -x): the left hand's rotation for the right hand's.
Quat mirror_left_right(const Quat& q) { return Quat(q.w(), q.x(), -q.y(), -q.z()); }

Vec3 axis_of(const std::string& a) {
  const float sign = a[0] == '-' ? -1.0f : 1.0f;
  const char c = a.back();
  return sign * (c == 'x' ? Vec3::UnitX() : (c == 'y' ? Vec3::UnitY() : Vec3::UnitZ()));
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

template <class T>
std::vector<std::string_view> names(const std::vector<T>& items) {
  std::vector<std::string_view> out;
  out.reserve(items.size());
  for (const auto& i : items) out.push_back(i.name);
  return out;
}

// Three numbers, or nullopt (problems filled when the text looked numeric but was not three valid numbers).
// A word that starts like a number (1, -2, .5, +3): the value is meant to be numeric.
bool looks_numeric(std::string_view w) {
  std::size_t i = 0;
  while (i < w.size() && (w[i] == '-' || w[i] == '+' || w[i] == '.')) ++i;
  return i < w.size() && w[i] >= '0' && w[i] <= '9';
}

std::optional<Vec3> numeric_vector(const std::vector<Word>& words, double limit, SymbolProblems& problems) {
  if (words.empty() || !looks_numeric(words[0].text)) return std::nullopt;
  if (words.size() != 3) {
    problems.push_back(
        {words[0].offset, "expected three numbers x y z (cm), found " + std::to_string(words.size())});
    return Vec3::Zero();
  }
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    double d = 0.0;
    if (!parse_number(words[k].text, d)) {
      problems.push_back({words[k].offset, "expected a number, found '" + std::string(words[k].text) + "'"});
      return Vec3::Zero();
    }
    if (std::abs(d) > limit) {
      problems.push_back({words[k].offset, std::string(words[k].text) + " cm is out of range (at most " +
                                               format(limit) + " cm)"});
      return Vec3::Zero();
    }
    v[k] = static_cast<float>(d);
  }
  return v;
}

}  // namespace

BodyVocabulary BodyVocabulary::build(const body::Skeleton& skeleton, const Vocabulary& vocabulary) {
  BodyVocabulary b;
  b.skeleton_ = &skeleton;
  b.vocabulary_ = &vocabulary;
  const auto rest = skeleton.rest_positions();
  for (const auto& l : vocabulary.landmarks()) {
    Vec3 p = Vec3::Zero();
    for (const auto& name : l.joints) p += rest[skeleton.require(name)];
    p /= static_cast<float>(l.joints.size());
    if (l.end_site) {
      const auto e = skeleton.end_site(skeleton.require(l.joints[0]));
      if (!e)
        throw Error("murml vocabulary: landmark " + l.name + ": joint " + l.joints[0] + " has no end site");
      p += *e;
    }
    if (l.head_top) p += skeleton.head_top();
    b.landmark_heights_.emplace_back(l.name, p.y());
  }
  for (const auto& h : vocabulary.heights()) {
    const float from = b.landmark_height(h.from);
    const float to = b.landmark_height(h.to);
    b.heights_.push_back(from + h.at * (to - from));
  }
  for (int a = 0; a < 2; ++a) {
    const ArmJoints& arm = vocabulary.arms()[a];
    const Vec3& s = rest[skeleton.require(arm.shoulder)];
    const Vec3& e = rest[skeleton.require(arm.elbow)];
    const Vec3& w = rest[skeleton.require(arm.wrist)];
    b.shoulder_[a] = s;
    b.arm_length_[a] = (e - s).norm() + (w - e).norm();
    if (b.arm_length_[a] <= 0.0f) throw Error("murml vocabulary: " + arm.name + " has no length");
    const std::string prefix = arm.side < 0 ? "r_" : "l_";
    const HandShapeTable& hands = vocabulary.hand_shapes();
    // At rest the fingers hang towards the middle finger's knuckle and the palm faces the body's midline.
    const Vec3 fingers = (rest[skeleton.require(prefix + hands.fingers()[1].joints[0])] - w).normalized();
    const Vec3 palm = -static_cast<float>(arm.side) * Vec3::UnitX();
    b.rest_fingers_[a] = fingers;
    b.rest_palm_[a] = (palm - fingers * palm.dot(fingers)).normalized();
    int k = 0;
    for (const auto& t : hands.thumb_joints()) b.hand_joints_[a][k++] = skeleton.require(prefix + t);
    for (const auto& f : hands.fingers()) {
      for (const auto& j : f.joints) b.hand_joints_[a][k++] = skeleton.require(prefix + j);
    }
  }
  b.origin_ = 0.5f * (b.shoulder_[0] + b.shoulder_[1]);
  b.half_shoulder_width_ = 0.5f * std::abs(b.shoulder_[1].x() - b.shoulder_[0].x());
  for (const auto& p : vocabulary.posture_joints()) {
    b.posture_joints_.emplace_back(p.name, skeleton.require(p.joint));
    b.posture_names_.push_back(p.name);
  }
  for (int j = 0; j < skeleton.size(); ++j) b.posture_names_.push_back(skeleton.name(j));
  for (const auto& f : vocabulary.face_controls()) b.posture_names_.push_back(f.name);
  for (const auto& c : vocabulary.face_controls()) {
    if (!c.joint.empty() && skeleton.limit(skeleton.require(c.joint)).kind != body::LimitKind::kHinge) {
      throw Error("murml vocabulary: face control " + c.name + " drives " + c.joint +
                  ", which is not a hinge");
    }
  }
  for (const auto& h : vocabulary.heights()) b.location_names_.push_back(h.name);
  for (const auto& l : vocabulary.laterals()) b.location_names_.push_back(l.name);
  for (const auto& d : vocabulary.distances()) b.location_names_.push_back(d.name);
  for (const auto& p : vocabulary.palm_orientations()) b.direction_names_.push_back(p.name);
  for (const auto& l1 : vocabulary.direction_letters()) {
    b.direction_names_.push_back(vocabulary.direction_prefix() + l1.letter);
    for (const auto& l2 : vocabulary.direction_letters()) {
      if (l1.letter != l2.letter)
        b.direction_names_.push_back(vocabulary.direction_prefix() + l1.letter + l2.letter);
    }
  }
  return b;
}

float BodyVocabulary::landmark_height(std::string_view name) const {
  for (const auto& [n, h] : landmark_heights_) {
    if (n == name) return h;
  }
  throw Error("murml vocabulary: unknown landmark '" + std::string(name) + "'");
}

std::optional<float> BodyVocabulary::height(std::string_view symbol) const {
  const auto& heights = vocabulary_->heights();
  for (std::size_t i = 0; i < heights.size(); ++i) {
    if (heights[i].name == symbol) return heights_[i];
  }
  return std::nullopt;
}

std::string BodyVocabulary::canonical(std::string_view symbol, std::size_t offset,
                                      SymbolProblems& problems) const {
  if (const Alias* a = vocabulary_->alias("symbol", symbol)) {
    problems.push_back({offset, a->alias + " is read as " + a->canonical + " (" + a->reason + ")", true});
    return a->canonical;
  }
  return std::string(symbol);
}

std::optional<Vec3> BodyVocabulary::location(std::string_view text, spec::Arm arm,
                                             SymbolProblems& problems) const {
  const auto words = split_words(text);
  if (words.empty()) {
    problems.push_back({0, "empty location: expected Loc<height> Loc<lateral> Loc<distance>"});
    return std::nullopt;
  }
  const std::size_t before = problems.size();
  if (auto v = numeric_vector(words, vocabulary_->limits().vector_cm, problems)) {
    if (problems.size() > before) return std::nullopt;
    return origin_ + 0.01f * *v;
  }
  const Vocabulary& voc = *vocabulary_;
  int h = -1, l = -1, d = -1;
  std::array<std::string, 3> given;
  bool ok = true;
  // Past kMaxProblemsPerValue problems the words are still read, but their problems only counted (no
  // messages, no suggestions): linear time on values of thousands of bad words.
  std::size_t more = 0;
  SymbolProblems scratch;
  const auto full = [&] { return problems.size() - before >= kMaxProblemsPerValue; };
  const auto add = [&](std::size_t offset, const auto& message) {
    if (full()) {
      ++more;
    } else {
      problems.push_back({offset, message()});
    }
  };
  for (const Word& w : words) {
    scratch.clear();
    const std::string name = canonical(w.text, w.offset, full() ? scratch : problems);
    const auto take = [&](int& slot, int index, int cls, const char* what) {
      if (slot >= 0) {
        add(w.offset, [&] { return std::string("two ") + what + ": " + given[cls] + " and " + name; });
        ok = false;
      }
      slot = index;
      given[cls] = name;
    };
    const auto find = [&](const auto& table) {
      for (std::size_t i = 0; i < table.size(); ++i) {
        if (table[i].name == name) return static_cast<int>(i);
      }
      return -1;
    };
    if (const int i = find(voc.heights()); i >= 0) {
      take(h, i, 0, "heights");
      continue;
    }
    if (const int i = find(voc.laterals()); i >= 0) {
      take(l, i, 1, "lateral positions");
      continue;
    }
    if (const int i = find(voc.distances()); i >= 0) {
      take(d, i, 2, "distances");
      continue;
    }
    ok = false;
    double number = 0.0;
    if (full()) {
      ++more;
    } else if (parse_number(w.text, number)) {
      problems.push_back({w.offset, "a location is three symbols or three numbers, not a mix"});
    } else if (is_direction_symbol(w.text)) {
      problems.push_back(
          {w.offset, "'" + std::string(w.text) +
                         "' is a direction; a location is Loc<height> Loc<lateral> Loc<distance>"});
    } else {
      problems.push_back({w.offset, "unknown location symbol '" + std::string(w.text) + "'" +
                                        suggest(w.text, location_names_)});
    }
  }
  if (more > 0) {
    problems.push_back({words.back().offset,
                        "... and " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s") +
                            " in this location (the first " + std::to_string(kMaxProblemsPerValue) +
                            " are reported)",
                        false, true});
  }
  if (!ok) return std::nullopt;
  std::string missing;
  const auto lacks = [&](int slot, const char* what, const auto& table) {
    if (slot >= 0) return;
    const auto n = names(table);
    missing += (missing.empty() ? "" : "; ") + std::string(what) + " (" + join(n, 6) + ")";
  };
  lacks(h, "a height", voc.heights());
  lacks(l, "a lateral position", voc.laterals());
  lacks(d, "a distance", voc.distances());
  if (!missing.empty()) {
    problems.push_back({0, "the location lacks " + missing});
    return std::nullopt;
  }
  return Vec3(origin_.x() + voc.laterals()[l].value * half_shoulder_width_, heights_[h],
              origin_.z() + voc.distances()[d].value * arm_length(arm));
}

bool BodyVocabulary::is_direction_symbol(std::string_view text) const {
  text = trim(text);
  const std::string& prefix = vocabulary_->direction_prefix();
  return text.substr(0, prefix.size()) == prefix || text.substr(0, 4) == "Palm";
}

std::optional<Vec3> BodyVocabulary::direction(std::string_view text, SymbolProblems& problems) const {
  const auto words = split_words(text);
  if (words.empty()) {
    problems.push_back({0, "empty direction: expected Dir<letters> (A T L R U D), Palm<...> or x y z"});
    return std::nullopt;
  }
  const std::size_t before = problems.size();
  if (auto v = numeric_vector(words, vocabulary_->limits().vector_cm, problems)) {
    if (problems.size() > before) return std::nullopt;
    if (v->norm() < 1e-6f) {
      problems.push_back({0, "the direction " + std::string(trim(text)) + " has no length"});
      return std::nullopt;
    }
    return v->normalized();
  }
  if (words.size() != 1) {
    problems.push_back({words[1].offset, "a direction is one symbol (DirAL, PalmU) or three numbers"});
    return std::nullopt;
  }
  const std::string name = canonical(words[0].text, words[0].offset, problems);
  std::string letters;
  for (const auto& p : vocabulary_->palm_orientations()) {
    if (p.name == name) letters = p.letters;
  }
  const std::string& prefix = vocabulary_->direction_prefix();
  if (letters.empty() && name.size() > prefix.size() && name.substr(0, prefix.size()) == prefix) {
    letters = name.substr(prefix.size());
  }
  if (letters.empty()) {
    problems.push_back(
        {words[0].offset, "unknown direction '" + name +
                              "': expected Dir followed by A T L R U D, a Palm symbol, or x y z" +
                              suggest(name, direction_names_)});
    return std::nullopt;
  }
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < letters.size(); ++i) {
    const DirectionLetter* found = nullptr;
    for (const auto& d : vocabulary_->direction_letters()) {
      if (d.letter == letters[i]) found = &d;
    }
    if (found == nullptr) {
      problems.push_back({words[0].offset, "unknown direction letter '" + std::string(1, letters[i]) +
                                               "' in " + name +
                                               ": the letters are A (away), T (towards), L, R, U, D" +
                                               suggest(name, direction_names_)});
      return std::nullopt;
    }
    sum += vec(found->vector);
  }
  if (sum.norm() < 1e-6f) {
    problems.push_back({words[0].offset, "the letters of " + name + " cancel out: no direction is left"});
    return std::nullopt;
  }
  return sum.normalized();
}

std::optional<float> BodyVocabulary::movement_distance(std::string_view text, spec::Arm arm,
                                                       SymbolProblems& problems) const {
  const std::string_view t = trim(text);
  double cm = 0.0;
  if (parse_number(t, cm)) {
    const double limit = vocabulary_->limits().distance_cm;
    if (cm < 0.0 || cm > limit) {
      problems.push_back(
          {0, "distance " + std::string(t) + " cm is out of range: expected 0 to " + format(limit) + " cm"});
      return std::nullopt;
    }
    return static_cast<float>(cm * 0.01);
  }
  const std::string name = canonical(t, 0, problems);
  for (const auto& d : vocabulary_->movement_distances()) {
    if (d.name == name) return d.value * arm_length(arm);
  }
  problems.push_back({0, "unknown distance '" + name + "': expected a number of centimetres or " +
                             alternatives(names(vocabulary_->movement_distances())) +
                             suggest(name, names(vocabulary_->movement_distances()))});
  return std::nullopt;
}

std::optional<float> BodyVocabulary::curve_parameter(CurveParameter which, std::string_view text,
                                                     SymbolProblems& problems) const {
  const int k = static_cast<int>(which);
  static constexpr const char* kNames[3] = {"extent", "roundness", "skewedness"};
  const auto& range = vocabulary_->curve_ranges()[k];
  const std::string_view t = trim(text);
  double v = 0.0;
  if (parse_number(t, v)) {
    if (v < range[0] || v > range[1]) {
      problems.push_back({0, std::string("curve ") + kNames[k] + " " + std::string(t) +
                                 " is out of range: expected " + format(range[0]) + " to " +
                                 format(range[1])});
      return std::nullopt;
    }
    return static_cast<float>(v);
  }
  const auto& table = k == 0 ? vocabulary_->curve_extents()
                             : (k == 1 ? vocabulary_->curve_roundness() : vocabulary_->curve_skewedness());
  const std::string name = canonical(t, 0, problems);
  for (const auto& s : table) {
    if (s.name == name) return s.value;
  }
  problems.push_back({0, std::string("unknown curve ") + kNames[k] + " '" + name +
                             "': expected a number from " + format(range[0]) + " to " + format(range[1]) +
                             " or " + alternatives(names(table)) + suggest(name, names(table))});
  return std::nullopt;
}

const CurveShapeSymbol* BodyVocabulary::curve_shape(std::string_view text, SymbolProblems& problems) const {
  const std::string name = canonical(trim(text), 0, problems);
  for (const auto& s : vocabulary_->curve_shapes()) {
    if (s.name == name) return &s;
  }
  problems.push_back({0, "unknown curve shape '" + name + "': expected " +
                             alternatives(names(vocabulary_->curve_shapes())) +
                             suggest(name, names(vocabulary_->curve_shapes()))});
  return nullptr;
}

std::optional<HandPosture> BodyVocabulary::hand_shape(std::string_view text, spec::Arm arm,
                                                      SymbolProblems& problems) const {
  HandShapeError error;
  const auto config = vocabulary_->hand_shapes().parse(text, &error);
  if (!config) {
    problems.push_back({error.offset, error.message});
    return std::nullopt;
  }
  return hand_posture(*config, arm);
}

HandPosture BodyVocabulary::hand_posture(const HandConfig& config, spec::Arm arm) const {
  const HandShapeTable& table = vocabulary_->hand_shapes();
  const body::Skeleton& s = *skeleton_;
  std::array<Quat, kHandJointCount> local;
  // Thumb: thumb1 turns about x, y then z, thumb2 and thumb3 about their hinge axes (right hand).
  const ThumbForm& thumb = table.thumb_forms()[config.thumb.form];
  ThumbAngles t = thumb.closed;
  if (thumb.open) {
    for (int k = 0; k < kThumbAngleCount; ++k)
      t[k] = (*thumb.open)[k] + (thumb.closed[k] - (*thumb.open)[k]) * config.thumb.opening;
  }
  const auto& right = hand_joints_[0];
  const auto about_first_axis = [&](int j, float degrees) {
    if (s.limit(j).kind == body::LimitKind::kHinge) return s.hinge(j).rotation(degrees * kDegToRad);
    if (s.limit(j).kind == body::LimitKind::kEuler) {
      const float angles[3] = {degrees * kDegToRad, 0.0f, 0.0f};
      return s.euler(j).rotation(angles);
    }
    return Quat::Identity();
  };
  local[0] = body::axis_angle(Vec3::UnitX(), t[0] * kDegToRad) *
             body::axis_angle(Vec3::UnitY(), t[1] * kDegToRad) *
             body::axis_angle(Vec3::UnitZ(), t[2] * kDegToRad);
  local[1] = about_first_axis(right[1], t[3]);
  local[2] = about_first_axis(right[2], t[4]);
  const Vec3 flex_axis = vec(table.flex_axis());
  for (int f = 0; f < kFingerCount; ++f) {
    const FingerDef& finger = table.fingers()[f];
    const FingerConfig& c = config.fingers[f];
    const FingerForm& form = table.finger_forms()[c.form];
    for (int k = 0; k < 3; ++k) {
      Quat q = body::axis_angle(flex_axis, form.flex[k] * c.opening * kDegToRad);
      if (k == 0 && c.abducted)
        q = q * body::axis_angle(vec(finger.spread_axis), finger.abduction * kDegToRad);
      local[3 + 3 * f + k] = q;
    }
  }
  HandPosture out;
  const auto& joints = hand_joints_[index(arm)];
  for (int i = 0; i < kHandJointCount; ++i) {
    FingerJointRotation& r = out.joints[i];
    r.joint = joints[i];
    const Quat q = arm == spec::Arm::kRight ? local[i] : mirror_left_right(local[i]);
    r.rotation = s.clamp(r.joint, q.normalized());
    switch (s.limit(r.joint).kind) {
      case body::LimitKind::kHinge:
        r.angles[0] = s.hinge(r.joint).angle(r.rotation);
        r.angle_count = 1;
        break;
      case body::LimitKind::kEuler: {
        const auto a = s.euler(r.joint).angles(r.rotation);
        r.angle_count = s.euler(r.joint).count;
        for (int k = 0; k < 3; ++k) r.angles[k] = k < r.angle_count ? a[k] : 0.0f;
        break;
      }
      default:
        r.angle_count = 0;
        break;
    }
  }
  return out;
}

std::optional<Quat> BodyVocabulary::hand_orientation(spec::Arm arm, const Vec3& fingers,
                                                     const Vec3& palm) const {
  if (fingers.norm() < 1e-6f || palm.norm() < 1e-6f) return std::nullopt;
  const Vec3 f = fingers.normalized();
  Vec3 p = palm.normalized();
  if (std::abs(f.dot(p)) > 0.995f) return std::nullopt;  // within about 6 degrees of parallel
  p = (p - f * p.dot(f)).normalized();
  // The rotation taking the rest frame (fingers, palm, fingers x palm) onto the wanted one.
  body::Mat3 rest, goal;
  rest << rest_fingers(arm), rest_palm(arm), rest_fingers(arm).cross(rest_palm(arm));
  goal << f, p, f.cross(p);
  return Quat(goal * rest.transpose()).normalized();
}

Vec3 BodyVocabulary::within_reach(const Vec3& p, spec::Arm arm, bool* clamped) const {
  const Vec3 d = p - shoulder(arm);
  const float limit = vocabulary_->reach() * arm_length(arm);
  const float n = d.norm();
  if (clamped != nullptr) *clamped = n > limit;
  if (n <= limit) return p;
  return shoulder(arm) + d * (limit / n);
}

int BodyVocabulary::posture_joint(std::string_view name) const {
  for (const auto& [n, j] : posture_joints_) {
    if (n == name) return j;
  }
  return skeleton_->find(name);
}

Quat BodyVocabulary::posture_rotation(int joint, const std::vector<double>& degrees) const {
  const PostureFrame& frame = vocabulary_->posture_frame_of(skeleton_->name(joint));
  Quat q = Quat::Identity();
  for (std::size_t k = 0; k < degrees.size() && k < 3; ++k) {
    q = q * body::axis_angle(axis_of(frame.axes[k]), static_cast<float>(degrees[k]) * kDegToRad);
  }
  return q;
}

const FaceControl* BodyVocabulary::face_control(std::string_view name) const {
  for (const auto& c : vocabulary_->face_controls()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace coverbal::murml
