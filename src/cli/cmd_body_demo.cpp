// coverbal body-demo -o OUTDIR: the right wrist visiting a grid of targets in front of the body, solved
// frame by frame by the arm IK within the joint limits, written as OUTDIR/body-demo.bvh.
#include <filesystem>
#include <iostream>

#include "body/pose.h"
#include "cli/command.h"
#include "ik/arm_ik.h"
#include "io/bvh.h"
#include "production/model_parts.h"

namespace coverbal::cli {
namespace {

std::string out_dir;
float fps = 60.0f;

// Minimum-jerk position profile s(t) on [0, 1].
float minimum_jerk(float t) { return t * t * t * (10.0f + t * (-15.0f + 6.0f * t)); }

int run() {
  const std::shared_ptr<const Model> data = Model::builtin();
  const body::Skeleton& s = data->parts().skeleton;
  const ik::ArmParameters& p = data->parts().arm;
  const ik::ArmModel arm = ik::ArmModel::build(s, spec::Arm::kRight, p);
  body::Pose pose(s);
  std::vector<body::Transform> model(s.size());
  body::local_to_model(s, pose, model);
  const body::Transform torso = model[arm.torso];
  const body::Vec3 shoulder = s.rest_positions()[arm.shoulder];
  const body::Vec3 rest_wrist = s.rest_positions()[arm.wrist];

  // The grid: three heights (belly, chest, shoulder) by three lateral places (right, center-right, center)
  // by two distances, visited row by row (reversing every other row, so each move is short).
  std::vector<body::Vec3> targets;
  const float heights[] = {-0.35f, -0.2f, -0.05f}, laterals[] = {-0.05f, 0.07f, 0.17f},
              distances[] = {0.28f, 0.38f};
  for (int d = 0; d < 2; ++d) {
    for (int h = 0; h < 3; ++h) {
      for (int l = 0; l < 3; ++l) {
        const int ll = (h % 2 == 0) ? l : 2 - l;
        targets.push_back(shoulder + body::Vec3(laterals[ll], heights[h], distances[d]));
      }
    }
  }
  targets.push_back(rest_wrist + body::Vec3(0.0f, 0.02f, 0.05f));

  const float move = 0.6f, hold = 0.3f;
  io::MotionClip clip;
  clip.fps = fps;
  clip.joint_count = s.size();
  body::Vec3 from = rest_wrist + body::Vec3(0.0f, 0.02f, 0.05f);
  float swivel = std::numeric_limits<float>::quiet_NaN();
  int limited = 0, frames = 0;
  const float dt = 1.0f / fps;
  for (const body::Vec3& to : targets) {
    const int n = static_cast<int>(std::lround((move + hold) * fps));
    for (int i = 0; i < n; ++i, ++frames) {
      const float t = std::min(1.0f, static_cast<float>(i) * dt / move);
      ik::ArmGoal g;
      g.wrist_position = from + (to - from) * minimum_jerk(t);
      // Fingers forward, palm to the left (Figure 2's right hand), as far as the wrist allows.
      g.has_orientation = true;
      g.hand_orientation = body::axis_angle(body::Vec3::UnitX(), -body::kPi / 2);
      g.previous_swivel = swivel;
      const ik::ArmSolution sol = ik::solve_arm(arm, p, torso, g, pose.local);
      swivel = sol.swivel;
      if (!sol.reached()) ++limited;
      clip.local_rotations.insert(clip.local_rotations.end(), pose.local.begin(), pose.local.end());
      clip.root_translations.push_back(body::Vec3::Zero());
    }
    from = to;
  }
  std::filesystem::create_directories(out_dir);
  const auto path = std::filesystem::path(out_dir) / "body-demo.bvh";
  io::write_bvh(path, s, clip);
  std::cout << "wrote " << path.string() << ": " << frames << " frames at " << fps << " fps, "
            << targets.size() << " targets"
            << (limited ? ", " + std::to_string(limited) + " frames limited by joint limits" : "") << "\n";
  return kOk;
}

const Register reg{{
    .setup =
        [](CLI::App& app) {
          auto* sub = app.add_subcommand("body-demo",
                                         "Write body-demo.bvh: the right wrist visiting a grid of targets");
          sub->add_option("-o,--output", out_dir, "Output folder")->required()->check(non_empty());
          sub->add_option("--fps", fps, "Frames per second")->check(finite_range(1.0, 1000.0));
          return sub;
        },
    .run = run,
    .order = 80,
}};

}  // namespace
}  // namespace coverbal::cli
