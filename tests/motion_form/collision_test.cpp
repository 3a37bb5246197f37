// The arms stay out of the torso, measured on the rendered BVH against the avatar's torso (the rings of
// data/avatar/body.json the viewer shows, carried by their joints): the elbow, the forearm and the upper
// arm's lower quarter, each point grown by its capsule's radius, in every frame of postures and movements
// that reach across and in front of the body.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body/torso_hull.h"
#include "common/embedded_data.h"
#include "motion.h"

namespace coverbal {
namespace {

namespace fs = std::filesystem;
using test::Rendered;

const fs::path& scratch() { return test::scratch("coverbal-collision-test"); }

const body::TorsoHull& hull() {
  static const body::TorsoHull h =
      body::TorsoHull::from_body_json(data::file("avatar/body.json"), builtin::skeleton());
  return h;
}

struct Deepest {
  double depth = 0.0;  // metres the arm's surface lies inside the torso's
  int frame = -1;
  std::string where;
};

// The deepest any arm's surface goes into the torso over the render's frames [from, to) (all by default),
// sampled every 5% of each segment.
Deepest deepest(const Rendered& r, int from = 0, int to = -1) {
  const auto& s = builtin::skeleton();
  const body::TorsoHull& h = hull();
  body::TorsoHullPose pose(h);
  Deepest out;
  if (to < 0) to = static_cast<int>(r.model.size());
  for (int f = from; f < to; ++f) {
    pose.update(r.model[f]);
    for (const char* side : {"r_", "l_"}) {
      const std::string p = side;
      const body::Vec3 shoulder = r.model[f][s.require(p + "shoulder")].translation;
      const body::Vec3 elbow = r.model[f][s.require(p + "elbow")].translation;
      const body::Vec3 wrist = r.model[f][s.require(p + "wrist")].translation;
      auto test = [&](const body::Vec3& x, float radius, const std::string& where) {
        const double depth = radius - pose.clearance(x);
        if (depth > out.depth) out = {depth, f, p + where};
      };
      for (int k = 15; k <= 20; ++k) {
        const float t = 0.05f * static_cast<float>(k);
        test(shoulder + t * (elbow - shoulder),
             h.upper_arm_radius[0] + t * (h.upper_arm_radius[1] - h.upper_arm_radius[0]),
             "upper arm at " + std::to_string(5 * k) + "%");
      }
      for (int k = 0; k <= 18; ++k) {
        const float t = 0.05f * static_cast<float>(k);
        test(elbow + t * (wrist - elbow),
             h.forearm_radius[0] + t * (h.forearm_radius[1] - h.forearm_radius[0]),
             "forearm at " + std::to_string(5 * k) + "%");
      }
    }
  }
  return out;
}

// A right-hand gesture holding `location` (with `palm` and `fingers`), or moving by `movement` (MURML
// constraints, inside <parallel>).
std::string gesture(const std::string& constraints) {
  return "<definition><utterance><specification>Look, <time id=\"t1\"/> this is how it goes, <time "
         "id=\"t2\"/> you see.</specification><behaviorspec id=\"g\"><gesture><affiliate onset=\"t1\" "
         "end=\"t2\"/><constraints>" +
         constraints + "</constraints></gesture></behaviorspec></utterance></definition>\n";
}

std::string posture(const std::string& location, const std::string& palm, const std::string& fingers) {
  return "<parallel><static scope=\"right_arm\" slot=\"HandShape\" value=\"BSflat\"/><static "
         "scope=\"right_arm\" slot=\"PalmOrientation\" value=\"" +
         palm + "\"/><static scope=\"right_arm\" slot=\"ExtFingerOrientation\" value=\"" + fingers +
         "\"/><static scope=\"right_arm\" slot=\"HandLocation\" value=\"" + location + "\"/></parallel>";
}

// The collision model is the torso the viewer shows: every vertex of the avatar's lofted torso (at rest, the
// closing poles aside) lies on the hull's surface, within the facets' chords.
TEST(Collision, TheHullIsTheAvatarsTorso) {
  const avatar::SkinnedMesh& mesh = builtin::avatar().body;
  const avatar::MeshPart* torso = mesh.part("torso");
  ASSERT_NE(torso, nullptr);
  std::vector<body::Transform> rest(static_cast<std::size_t>(builtin::skeleton().size()));
  body::local_to_model(builtin::skeleton(), body::Pose(builtin::skeleton()), rest);
  body::TorsoHullPose pose(hull());
  pose.update(rest);
  int measured = 0;
  double worst = 0.0;
  for (std::uint32_t v = torso->first_vertex; v < torso->first_vertex + torso->vertex_count; ++v) {
    const float c = pose.clearance(mesh.positions[v]);
    if (!std::isfinite(c)) continue;  // a pole, above or below the rings
    worst = std::max(worst, static_cast<double>(std::abs(c)));
    ++measured;
  }
  EXPECT_GT(measured, 200);
  EXPECT_LE(worst, 0.002);
}

// Figure 2's two hands held apart in front of the chest: while the stroke and the hold show them, the arms
// are beside the torso, within contact; on the way there and back a little deeper where the swivel lags.
TEST(Collision, FigureTwosArmsAreOutside) {
  const Rendered r =
      test::render(fs::path(COVERBAL_SOURCE_DIR) / "examples" / "figure2.xml", scratch() / "figure2");
  ASSERT_EQ(r.run.status, 0) << r.run.out;
  double from = 0.0, to = 0.0;
  for (const auto& p : r.timeline["gestures"][0]["phases"]) {
    if (p["type"] == "stroke") from = p["start"].get<double>();
    if (p["type"] == "hold") to = p["end"].get<double>();
  }
  ASSERT_LT(from, to);
  const Deepest shown = deepest(r, r.frame_at(from), r.frame_at(to) + 1);
  EXPECT_LE(shown.depth, builtin::arm_parameters().collision_contact + 0.002)
      << "frame " << shown.frame << ", " << shown.where;
  const Deepest d = deepest(r);
  EXPECT_LE(d.depth, 0.02) << "frame " << d.frame << ", " << d.where;
}

// Not in the list: the right hand at the left of the stomach, near (LocStomach LocCenterLeft LocNear): the
// shoulder's cone allows no swivel that takes the upper arm out of the chest (56 mm deep while held, 94 mm
// on the way back); the wrist's target would have to move away from the body.
TEST(Collision, ArmsStayOutOfTheTorso) {
  struct Case {
    const char* name;
    std::string constraints;
  };
  const std::vector<Case> cases = {
      {"stomach_near", posture("LocStomach LocCenter LocNear", "DirU", "DirA")},
      {"chest_palm_to_body", posture("LocChest LocCenterRight LocNorm", "DirT", "DirU")},
      {"chest_left_near", posture("LocChest LocLeft LocNear", "DirT", "DirL")},
      {"chest_center_near", posture("LocChest LocCenter LocNear", "DirD", "DirL")},
      {"shoulder_left", posture("LocShoulder LocCenterLeft LocNorm", "DirT", "DirU")},
      {"lower_chest_right_near", posture("LocLowerChest LocCenterRight LocNear", "DirL", "DirA")},
      {"stomach_palm_out", posture("LocStomach LocCenterRight LocNorm", "DirA", "DirL")},
      {"sweep_across",
       "<parallel><static scope=\"right_arm\" slot=\"HandShape\" value=\"BSflat\"/><dynamic "
       "scope=\"right_arm\" slot=\"HandLocation\"><dynamicElement type=\"linear\"><value type=\"start\" "
       "name=\"LocStomach LocCenterRight LocNear\"/><value type=\"end\" name=\"LocChest LocLeft "
       "LocNear\"/></dynamicElement></dynamic></parallel>"},
      {"both_near",
       "<symmetrical dominant=\"right_arm\" symmetry=\"SymMS\"><parallel><static slot=\"HandShape\" "
       "value=\"BSflat\"/><static slot=\"PalmOrientation\" value=\"DirL\"/><static "
       "slot=\"ExtFingerOrientation\" value=\"DirA\"/><static slot=\"HandLocation\" value=\"LocStomach "
       "LocCenterRight LocNear\"/></parallel></symmetrical>"},
  };
  // The same model without torso avoidance: the arm may press as deep as it likes.
  const fs::path unguarded = scratch() / "unguarded";
  fs::create_directories(unguarded / "ik");
  {
    nlohmann::json arm = nlohmann::json::parse(data::file("ik/arm.json"));
    arm["collision"]["contact"] = 0.1;
    std::ofstream(unguarded / "ik" / "arm.json") << arm.dump();
  }
  double guarded = 0.0, unguarded_total = 0.0;
  for (const Case& c : cases) {
    const Rendered r = test::render_text(scratch(), c.name, gesture(c.constraints));
    ASSERT_EQ(r.run.status, 0) << c.name << ": " << r.run.out;
    const Deepest d = deepest(r);
    const Rendered u =
        test::render(scratch() / (std::string(c.name) + ".xml"), scratch() / (std::string(c.name) + "_u"),
                     "-q --model " + unguarded.string());
    ASSERT_EQ(u.run.status, 0) << c.name << ": " << u.run.out;
    const Deepest du = deepest(u);
    // Within contact wherever a swivel the shoulder allows clears the torso, a little deeper between the
    // points the IK tests and where the swivel's rate limit lags a movement.
    EXPECT_LE(d.depth, 0.035) << c.name << ": frame " << d.frame << ", " << d.where;
    EXPECT_LE(d.depth, du.depth + 1e-3) << c.name << ": unguarded " << du.depth << " m";
    guarded += d.depth;
    unguarded_total += du.depth;
    std::printf("%-24s %5.1f mm at frame %d (%s); without avoidance %5.1f mm\n", c.name, 1000 * d.depth,
                d.frame, d.where.c_str(), 1000 * du.depth);
  }
  // Without avoidance the same movements go in three times as deep (or more).
  EXPECT_LE(guarded, unguarded_total / 3.0);
}

}  // namespace
}  // namespace coverbal
