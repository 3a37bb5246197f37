#include "murml/docs.h"

#include <cstdio>

namespace coverbal::murml {
namespace {

std::string num(double v, int decimals = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  // Trim trailing zeros (0.500 -> 0.5, 2.000 -> 2).
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

std::string degrees(const ThumbAngles& a) {
  std::string out;
  for (const float d : a) out += (out.empty() ? "" : ", ") + num(d);
  return out;
}

std::string code(const std::string& s) { return "`" + s + "`"; }

}  // namespace

std::string vocabulary_markdown(const BodyVocabulary& bv) {
  const Vocabulary& v = bv.vocabulary();
  const HandShapeTable& h = v.hand_shapes();
  std::string md;
  const auto line = [&](const std::string& s) { md += s + "\n"; };

  line("### Locations (HandLocation)");
  line("");
  line(
      "A location is one height, one lateral and one distance symbol in any order (`LocChest LocCenterRight "
      "LocNorm`), or three numbers `x y z`: centimetres from the midpoint between the shoulder joints, body "
      "frame "
      "(x to the agent's left, y up, z forward). It is the wrist's target. Symbols are placed on landmarks "
      "of the "
      "skeleton, so they scale with the body; the metres are those of the standard body. A location farther "
      "than " +
      num(v.reach()) + " arm lengths from the arm's shoulder is pulled onto that sphere.");
  line("");
  line("| Landmark | Joints | Height on the standard body (m) |");
  line("|---|---|---|");
  for (const auto& l : v.landmarks()) {
    std::string joints;
    for (const auto& j : l.joints) joints += (joints.empty() ? "" : ", ") + code(j);
    if (l.end_site) joints += " (end of the bone)";
    if (l.head_top) joints += " (top of the head)";
    line("| " + l.name + " | " + joints + " | " + num(bv.landmark_height(l.name)) + " |");
  }
  line("");
  line("| Height | Definition | y (m) |");
  line("|---|---|---|");
  for (const auto& s : v.heights()) {
    line("| " + code(s.name) + " | " + s.from + " + " + num(s.at) + " × (" + s.to + " − " + s.from + ") | " +
         num(*bv.height(s.name)) + " |");
  }
  line("");
  line("Lateral positions, in units of " + v.text("laterals_unit") + " (" + num(bv.half_shoulder_width()) +
       " m):");
  line("");
  line("| Lateral | Units | x (m) |");
  line("|---|---|---|");
  for (const auto& s : v.laterals()) {
    line("| " + code(s.name) + " | " + num(s.value) + " | " +
         num(bv.origin().x() + s.value * bv.half_shoulder_width()) + " |");
  }
  line("");
  line("Distances, in units of " + v.text("distances_unit") + " (" + num(bv.arm_length(spec::Arm::kRight)) +
       " m):");
  line("");
  line("| Distance | Arm lengths | z (m) |");
  line("|---|---|---|");
  for (const auto& s : v.distances()) {
    line("| " + code(s.name) + " | " + num(s.value) + " | " +
         num(bv.origin().z() + s.value * bv.arm_length(spec::Arm::kRight)) + " |");
  }
  line("");

  line(
      "### Directions (PalmOrientation, ExtFingerOrientation, GazeDirection, movement directions, curve "
      "normals)");
  line("");
  line("`" + v.direction_prefix() +
       "` followed by any sequence of the letters below: the normalized sum of their "
       "vectors (`DirAL` is forward-left, `DirARAA` mostly forward). Palm orientations name the palm's "
       "normal. Three "
       "numbers `x y z` give a direction in the body frame; with `mode=\"pointTo\"` a point (centimetres "
       "from the "
       "shoulder midpoint) to aim at.");
  line("");
  line("| Letter | Vector | Meaning |");
  line("|---|---|---|");
  for (const auto& d : v.direction_letters()) {
    line("| " + std::string(1, d.letter) + " | (" + num(d.vector[0]) + ", " + num(d.vector[1]) + ", " +
         num(d.vector[2]) + ") | " + d.description + " |");
  }
  line("");
  line("| Palm orientation | Direction |");
  line("|---|---|");
  for (const auto& p : v.palm_orientations())
    line("| " + code(p.name) + " | " + code(v.direction_prefix() + p.letters) + " |");
  line("");

  line("### Movement distances (value type distance)");
  line("");
  line("Bare numbers are centimetres; the symbols are in units of " +
       v.text("movement_distances_unit").substr(0, 16) + " (" + num(bv.arm_length(spec::Arm::kRight)) +
       " m). Chops given by directions move " + num(v.relative_distance()) + " arm lengths.");
  line("");
  line("| Distance | Arm lengths | m |");
  line("|---|---|---|");
  for (const auto& s : v.movement_distances()) {
    line("| " + code(s.name) + " | " + num(s.value) + " | " +
         num(s.value * bv.arm_length(spec::Arm::kRight)) + " |");
  }
  line("");

  line("### Curves (dynamicElement type=\"curve\")");
  line("");
  line(
      "A curve needs start (or a previous segment), end and shape; normal (the plane's normal, default the "
      "frontal plane), extent, roundness and skewedness are optional. Extent: the arc's height over its "
      "chord "
      "(its sagitta) is extent × half the chord, so its central angle is 4·atan(extent): 1 a semicircle, "
      "0.577 the 120° arc three of which make a circle; each arc of an S, over its half of the chord, is as "
      "high as a C of 0.37 × the extent there. The motor layer places two inner points per curve (3 position "
      "constraints with the end) from these.");
  line("");
  line("| Shape | Description |");
  line("|---|---|");
  for (const auto& s : v.curve_shapes()) line("| " + code(s.name) + " | " + s.description + " |");
  line("");
  const char* params[3] = {"extent", "roundness", "skewedness"};
  const std::vector<ScalarSymbol>* tables[3] = {&v.curve_extents(), &v.curve_roundness(),
                                                &v.curve_skewedness()};
  line("| Parameter | Range | Default | Names |");
  line("|---|---|---|---|");
  for (int k = 0; k < 3; ++k) {
    std::string names;
    for (const auto& s : *tables[k]) names += (names.empty() ? "" : ", ") + code(s.name) + " " + num(s.value);
    line(std::string("| ") + params[k] + " | " + num(v.curve_ranges()[k][0]) + " to " +
         num(v.curve_ranges()[k][1]) + " | " + num(v.curve_defaults()[k]) + " | " + names + " |");
  }
  line("");

  line("### Hand shapes (HandShape)");
  line("");
  line(h.description());
  line("");
  line("| Shape | Class | Definition | Description |");
  line("|---|---|---|---|");
  for (const auto& s : h.shapes()) {
    std::string def;
    for (const auto& m : s.modifiers) def += "(" + m + ") ";
    def += "thumb " + s.thumb + (s.thumb_opening.empty() ? "" : " " + s.thumb_opening);
    line("| " + code(s.name) + " | " + s.klass + " | " + def + " | " + s.description + " |");
  }
  line("");
  line(
      "Modifiers: `(FB<form> <fingers> [opening])`, `(FB<n><form> [opening])` for finger n, `(FAdd "
      "<fingers>)`, "
      "`(FAbd <fingers>)`, `(Th<form> [opening])`. Fingers: `" +
      h.all_fingers() + "` or any of:");
  line("");
  line("| Finger | Selector | Number | Spread under FAbd (°) |");
  line("|---|---|---|---|");
  for (const auto& f : h.fingers()) {
    line("| " + f.name + " | " + code(f.selector) + " | " + std::to_string(f.number) + " | " +
         num(f.abduction) + " |");
  }
  line("");
  line("| Finger form | Written | Bend at the three joints, closed (°) | Default opening | Description |");
  line("|---|---|---|---|---|");
  for (const auto& f : h.finger_forms()) {
    std::string written = code("FB" + f.name);
    for (const auto& s : f.spellings) written += ", " + code("FB<n>" + s);
    line("| " + f.name + " | " + written + " | " + num(f.flex[0]) + ", " + num(f.flex[1]) + ", " +
         num(f.flex[2]) + " | " + (f.opening.empty() ? "—" : f.opening) + " | " + f.description + " |");
  }
  line("");
  line("| Opening | Fraction of the closed bend | Description |");
  line("|---|---|---|");
  for (const auto& o : h.openings())
    line("| " + code(o.name) + " | " + num(o.value) + " | " + o.description + " |");
  line("");
  line("| Spreading | Description |");
  line("|---|---|");
  for (const auto& s : h.spread_modifiers()) line("| " + code(s.name) + " | " + s.description + " |");
  line("");
  line(h.thumb_description());
  line("");
  line("| Thumb form | Modifier | Closed (°) | Open (°) | Description |");
  line("|---|---|---|---|---|");
  for (const auto& t : h.thumb_forms()) {
    line("| " + code(t.name) + " | " + (t.modifier ? "yes" : "no (shapes only)") + " | " + degrees(t.closed) +
         " | " + (t.open ? degrees(*t.open) : "—") + " | " + t.description + " |");
  }
  line("");
  line(h.axes_description());
  line("");

  line("### Aliases (read with a warning)");
  line("");
  line("| Kind | Written | Read as | Why |");
  line("|---|---|---|---|");
  for (const auto& a : v.aliases()) {
    line("| " + a.kind + " | " + code(a.alias) + " | " + code(a.canonical) + " | " + a.reason + " |");
  }
  line("");

  line("### Keyframed postures (keyframing)");
  line("");
  line(v.text("posture_frames_description"));
  line("");
  line("| Frame | a1, a2, a3 about | Joints |");
  line("|---|---|---|");
  for (const auto& f : v.posture_frames()) {
    std::string joints;
    for (const auto& r : v.posture_frame_rules()) {
      if (r.frame != f.name) continue;
      for (const auto& j : r.joints) joints += (joints.empty() ? "" : ", ") + code(j);
    }
    line("| " + f.name + " | " + f.axes[0] + ", " + f.axes[1] + ", " + f.axes[2] + " | " + joints + " |");
  }
  line("");
  line(v.text("posture_joints_description") +
       " Any coverbal joint name (`coverbal skeleton`) is accepted too.");
  line("");
  line("| Posture name | coverbal joint |");
  line("|---|---|");
  for (const auto& p : v.posture_joints()) line("| " + code(p.name) + " | " + code(p.joint) + " |");
  line("");
  line(v.text("face_controls_description"));
  line("");
  line("| Face control | Drives |");
  line("|---|---|");
  for (const auto& c : v.face_controls()) {
    std::string drives;
    if (!c.joint.empty()) {
      drives = code(c.joint) + ", " + num(c.degrees) + "° per unit";
    } else if (c.ignored()) {
      drives = "nothing (ignored, with a warning)";
    } else {
      if (!c.positive.empty()) drives = code(c.positive) + " (positive)";
      if (!c.negative.empty()) drives += (drives.empty() ? "" : ", ") + code(c.negative) + " (negative)";
      if (c.scale != 1.0f) drives += ", × " + num(c.scale);
    }
    line("| " + code(c.name) + " | " + drives + " |");
  }
  return md;
}

}  // namespace coverbal::murml
