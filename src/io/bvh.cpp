#include "io/bvh.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.h"
#include "io/atomic_file.h"

namespace coverbal::io {

namespace {

using body::Quat;
using body::Vec3;

constexpr double kCm = 100.0;

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// Z, X, Y Euler angles in degrees with R = Rz(z) * Rx(x) * Ry(y), computed in double: the principal triple
// (x in [-90, 90]), or with `previous` (the joint's triple in the frame before) the equivalent triple
// closest to it — the other solution (z + 180, 180 - x, y + 180) or either with whole turns added — so that
// the curves a tool interpolates or filters do not jump by 180 or 360 degrees where the rotation does not.
void zxy_degrees(const Quat& qf, const double* previous, double out[3]) {
  const Eigen::Matrix3d m = qf.cast<double>().normalized().toRotationMatrix();
  // For R = Rz(a) Rx(b) Ry(c): R(2,1) = sin b, R(0,1) = -sin a cos b, R(1,1) = cos a cos b,
  // R(2,0) = -cos b sin c, R(2,2) = cos b cos c.
  const double sb = std::clamp(m(2, 1), -1.0, 1.0);
  double a, b = std::asin(sb), c;
  const bool locked = std::abs(sb) >= 1.0 - 1e-12;
  if (!locked) {
    a = std::atan2(-m(0, 1), m(1, 1));
    c = std::atan2(-m(2, 0), m(2, 2));
  } else {
    // Gimbal lock: x = +90 fixes z + y, x = -90 fixes z - y (atan2(R(1,0), R(0,0)) either way).
    a = std::atan2(m(1, 0), m(0, 0));
    c = 0.0;
  }
  out[0] = a * kDegrees;
  out[1] = b * kDegrees;
  out[2] = c * kDegrees;
  if (previous == nullptr) return;
  if (locked) {
    // The y of the frame before kept, z what the rotation leaves.
    out[2] = previous[2];
    out[0] += sb > 0.0 ? -previous[2] : previous[2];
  }
  const auto nearest = [](double angle, double to) {
    return angle + 360.0 * std::round((to - angle) / 360.0);
  };
  double best[3] = {out[0], out[1], out[2]}, best_distance = 0.0;
  for (int solution = 0; solution < (locked ? 1 : 2); ++solution) {
    double t[3] = {out[0], out[1], out[2]};
    if (solution == 1) {
      t[0] += 180.0;
      t[1] = 180.0 - t[1];
      t[2] += 180.0;
    }
    double distance = 0.0;
    for (int k = 0; k < 3; ++k) {
      t[k] = nearest(t[k], previous[k]);
      distance += (t[k] - previous[k]) * (t[k] - previous[k]);
    }
    if (solution == 0 || distance < best_distance) {
      std::copy(t, t + 3, best);
      best_distance = distance;
    }
  }
  std::copy(best, best + 3, out);
}

// Formats with up to `decimals` places, trimming trailing zeros ("-0" becomes "0"), locale-independent.
void append_number(std::string& s, double v, int decimals) {
  char buf[64];
  const double scale = std::pow(10.0, decimals);
  v = std::round(v * scale) / scale;
  if (v == 0.0) v = 0.0;  // no negative zero
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec != std::errc()) {
    s += "0";
    return;
  }
  char* p = end;
  while (p > buf && p[-1] == '0') --p;
  if (p > buf && p[-1] == '.') --p;
  s.append(buf, p);
}

void write_joint(std::string& out, const body::Skeleton& s, int j, int depth) {
  const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  out += indent + (j == 0 ? "ROOT " : "JOINT ") + s.name(j) + "\n" + indent + "{\n";
  const Vec3 o = j == 0 ? Vec3::Zero() : s.offset(j);
  out += indent + "  OFFSET ";
  for (int k = 0; k < 3; ++k) {
    if (k) out += ' ';
    append_number(out, o[k] * kCm, 4);
  }
  out += "\n";
  out += indent + (j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                          : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
  const auto children = s.children(j);
  for (int c : children) write_joint(out, s, c, depth + 1);
  if (children.empty()) {
    const Vec3 e = s.end_site(j).value_or(Vec3::Zero());
    out += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET ";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ' ';
      append_number(out, e[k] * kCm, 4);
    }
    out += "\n" + indent + "  }\n";
  }
  out += indent + "}\n";
}

// BVH lists joints in the order of the hierarchy's text: depth first, children in order. The skeleton's
// order is depth first too, but children may be listed in another order: follow the text.
void text_order(const body::Skeleton& s, int j, std::vector<int>& order) {
  order.push_back(j);
  for (int c : s.children(j)) text_order(s, c, order);
}

}  // namespace

std::string bvh_text(const body::Skeleton& s, const MotionClip& clip) {
  if (clip.joint_count != s.size()) throw Error("BVH: the clip's joint count does not match the skeleton");
  const int frames = clip.frame_count();
  if (static_cast<int>(clip.root_translations.size()) != frames) {
    throw Error("BVH: the clip needs one root translation per frame");
  }
  if (!(clip.fps > 0.0f) || !std::isfinite(clip.fps)) throw Error("BVH: the frame rate must be positive");
  for (std::size_t i = 0; i < clip.local_rotations.size(); ++i) {
    if (!clip.local_rotations[i].coeffs().allFinite()) {
      throw Error("BVH: frame " + std::to_string(i / static_cast<std::size_t>(clip.joint_count)) +
                  ", joint '" + s.name(static_cast<int>(i % static_cast<std::size_t>(clip.joint_count))) +
                  "': the rotation is not finite");
    }
  }
  for (int f = 0; f < frames; ++f) {
    // Beyond 1e7 cm the fixed-point text would not fit its buffer.
    if (!clip.root_translations[f].allFinite() || clip.root_translations[f].cwiseAbs().maxCoeff() > 1e5f) {
      throw Error("BVH: frame " + std::to_string(f) +
                  ": the root translation is not finite or beyond 100 km");
    }
  }
  std::string out = "HIERARCHY\n";
  write_joint(out, s, 0, 0);
  std::vector<int> order;
  text_order(s, 0, order);
  out += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: ";
  append_number(out, 1.0 / clip.fps, 7);
  out += "\n";
  out.reserve(out.size() + static_cast<std::size_t>(frames) * (order.size() * 3 + 3) * 9);
  const Vec3& root_rest = s.offset(0);
  std::vector<double> angles(order.size() * 3);  // each joint's triple in the frame before
  for (int f = 0; f < frames; ++f) {
    const auto rot = clip.frame(f);
    const Vec3 p = root_rest + clip.root_translations[f];
    for (int k = 0; k < 3; ++k) {
      append_number(out, p[k] * kCm, 4);
      out += ' ';
    }
    for (std::size_t n = 0; n < order.size(); ++n) {
      double* e = &angles[n * 3];
      const double previous[3] = {e[0], e[1], e[2]};
      zxy_degrees(rot[order[n]], f == 0 ? nullptr : previous, e);
      for (int k = 0; k < 3; ++k) {
        append_number(out, e[k], 4);
        out += (n + 1 == order.size() && k == 2) ? '\n' : ' ';
      }
    }
  }
  return out;
}

void write_bvh(const std::filesystem::path& path, const body::Skeleton& skeleton, const MotionClip& clip) {
  write_file_atomically(path, bvh_text(skeleton, clip));
}

namespace {

class Lexer {
 public:
  explicit Lexer(std::string_view t) : text_(t) {}
  // The next whitespace-separated token, or empty at the end.
  std::string_view next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::string_view expect(std::string_view what) {
    const std::string_view t = next();
    if (t != what) fail("expected '" + std::string(what) + "', found '" + std::string(t) + "'");
    return t;
  }
  double number() {
    const std::string_view t = next();
    double v = 0.0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v)) {
      fail("expected a number, found '" + std::string(t) + "'");
    }
    return v;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error("BVH line " + std::to_string(line_) + ": " + what);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

void parse_joint(Lexer& lx, BvhFile& f, int parent, int depth) {
  if (depth > 256) lx.fail("hierarchy nested too deeply");
  BvhJoint j;
  j.name = std::string(lx.next());
  if (j.name.empty()) lx.fail("expected a joint name");
  j.parent = parent;
  lx.expect("{");
  lx.expect("OFFSET");
  for (int k = 0; k < 3; ++k) j.offset[k] = static_cast<float>(lx.number() / kCm);
  lx.expect("CHANNELS");
  const double n = lx.number();
  if (n != 3 && n != 6) lx.fail("expected 3 or 6 channels");
  for (int k = 0; k < static_cast<int>(n); ++k) {
    const std::string_view c = lx.next();
    const bool axis = c.size() == 9 && c[0] >= 'X' && c[0] <= 'Z';
    if (axis && c.substr(1) == "position") {
      if (parent >= 0) lx.fail("joint '" + j.name + "': only the root may have position channels");
    } else if (!(axis && c.substr(1) == "rotation")) {
      lx.fail("joint '" + j.name + "': unknown channel '" + std::string(c) + "'");
    }
    j.channels.emplace_back(c);
  }
  const int index = static_cast<int>(f.joints.size());
  f.joints.push_back(j);
  for (;;) {
    const std::string_view t = lx.next();
    if (t == "}") return;
    if (t == "JOINT") {
      parse_joint(lx, f, index, depth + 1);
    } else if (t == "End") {
      lx.expect("Site");
      lx.expect("{");
      lx.expect("OFFSET");
      f.joints[index].has_end_site = true;
      for (int k = 0; k < 3; ++k) f.joints[index].end_site[k] = static_cast<float>(lx.number() / kCm);
      lx.expect("}");
    } else {
      lx.fail("expected JOINT, End Site or '}', found '" + std::string(t) + "'");
    }
  }
}

Quat channel_rotation(std::string_view channel, double degrees) {
  const float a = static_cast<float>(degrees * 3.14159265358979323846 / 180.0);
  const int axis = channel[0] == 'X' ? 0 : (channel[0] == 'Y' ? 1 : 2);
  return body::axis_angle(Vec3::Unit(axis), a);
}

}  // namespace

BvhFile parse_bvh(std::string_view text) {
  Lexer lx(text);
  BvhFile f;
  lx.expect("HIERARCHY");
  lx.expect("ROOT");
  parse_joint(lx, f, -1, 0);
  lx.expect("MOTION");
  lx.expect("Frames:");
  const double frames = lx.number();
  if (frames < 0 || frames > 1e7 || frames != std::floor(frames)) lx.fail("bad frame count");
  lx.expect("Frame");
  lx.expect("Time:");
  f.frame_time = static_cast<float>(lx.number());
  if (!(f.frame_time > 0.0f)) lx.fail("the frame time must be positive");
  f.motion.fps = 1.0f / f.frame_time;
  f.motion.joint_count = static_cast<int>(f.joints.size());
  // Each value takes at least two characters ("0 "): a frame count the text cannot hold is not reserved.
  const std::size_t values_per_frame = std::max<std::size_t>(1, f.joints.size());
  f.motion.local_rotations.reserve(
      std::min(static_cast<std::size_t>(frames), text.size() / (2 * values_per_frame)) * f.joints.size());
  for (int fr = 0; fr < static_cast<int>(frames); ++fr) {
    Vec3 root = Vec3::Zero();
    for (const BvhJoint& j : f.joints) {
      Quat q = Quat::Identity();
      // parse_joint() admitted only [XYZ]rotation, and [XYZ]position on the root.
      for (const std::string& c : j.channels) {
        const double v = lx.number();
        if (c[1] == 'p') {
          root[c[0] - 'X'] = static_cast<float>(v / kCm);
        } else {
          q = q * channel_rotation(c, v);
        }
      }
      f.motion.local_rotations.push_back(q.normalized());
    }
    f.motion.root_translations.push_back(root);
  }
  if (!lx.next().empty()) lx.fail("unexpected text after the last frame");
  return f;
}

}  // namespace coverbal::io
