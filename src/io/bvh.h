// BVH motion files (Biovision hierarchy): the whole skeleton with H-Anim joint names, offsets and positions
// in centimetres, the root with six channels (Xposition Yposition Zposition Zrotation Xrotation Yrotation),
// every other joint with three (Zrotation Xrotation Yrotation), leaves closed by End Sites. The first frame
// has each rotation's principal angles (X in [-90, 90]); every later one the equivalent angles nearest the
// frame before, so the curves stay continuous (they may leave [-180, 180] where a joint keeps turning).
// The layout that three.js's BVHLoader and Blender's importer read. The root's OFFSET is zero and its position channels
// carry its absolute position, so no reader adds the offset twice.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "body/skeleton.h"
#include "io/clip.h"

namespace coverbal::io {

// The BVH text of a clip (its frame count and rate as recorded).
std::string bvh_text(const body::Skeleton& skeleton, const MotionClip& clip);

// Writes the BVH atomically; throws coverbal::Error when the file cannot be written.
void write_bvh(const std::filesystem::path& path, const body::Skeleton& skeleton, const MotionClip& clip);

// A BVH file as read back: the hierarchy and the motion, rotations as quaternions.
struct BvhJoint {
  std::string name;
  int parent = -1;
  body::Vec3 offset = body::Vec3::Zero();  // metres
  std::vector<std::string> channels;
  bool has_end_site = false;
  body::Vec3 end_site = body::Vec3::Zero();
};

struct BvhFile {
  std::vector<BvhJoint> joints;
  float frame_time = 0.0f;
  MotionClip motion;  // root_translations: the root's absolute position in metres
};

// Parses BVH text; throws coverbal::Error naming the line on malformed input.
BvhFile parse_bvh(std::string_view text);

}  // namespace coverbal::io
