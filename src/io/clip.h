// A recorded performance, as the file writers take it: the whole body's local rotations and the face's
// named weight channels, sampled at a fixed frame rate from time 0 (the WAV's first sample).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "body/math.h"
#include "body/skeleton.h"

namespace coverbal::io {

struct MotionClip {
  float fps = 60.0f;
  int joint_count = 0;
  // Frame f, joint j: local_rotations[f * joint_count + j]; root_translations[f] (body frame, metres,
  // added to the root's rest offset).
  std::vector<body::Quat> local_rotations;
  std::vector<body::Vec3> root_translations;

  int frame_count() const {
    return joint_count == 0 ? 0 : static_cast<int>(local_rotations.size()) / joint_count;
  }
  std::span<const body::Quat> frame(int f) const {
    return std::span<const body::Quat>(local_rotations)
        .subspan(static_cast<std::size_t>(f) * joint_count, joint_count);
  }
};

// Face channels: weights in [0, 1] per frame. Names are the ones of data/face (viseme_sil ... viseme_ou,
// brow_up, brow_down, blink, happy, sad, angry, surprised).
struct FaceClip {
  float fps = 60.0f;
  std::vector<std::string> channels;
  std::vector<float> weights;  // frame f, channel c: weights[f * channels.size() + c]

  int frame_count() const {
    return channels.empty() ? 0 : static_cast<int>(weights.size() / channels.size());
  }
};

}  // namespace coverbal::io
