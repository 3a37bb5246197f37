// The performance as a binary glTF 2.0 file (OUTDIR/animation.glb): the avatar skinned to every joint of the
// skeleton (nodes named after the H-Anim joints, inverse bind matrices of the rest pose), and one animation
// "utterance" with a rotation channel per joint, the root's translation and the face mesh's morph-target
// weights (targets named after the face channels). Opens in Blender, three.js and game engines.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "avatar/avatar.h"
#include "body/skeleton.h"
#include "io/clip.h"

namespace coverbal::avatar {

// The GLB bytes of `avatar` performing `motion` (all joints of `skeleton`, frame 0 at time 0) and `face`
// (its channels must be morph targets of the avatar; missing ones stay 0; an empty clip animates no
// weights). Throws coverbal::Error on a clip that does not fit: wrong joint count, no frames, a
// non-positive frame rate, non-finite or non-unit rotations, unknown or repeated face channels, weights
// outside [0, 1].
std::vector<std::uint8_t> glb_bytes(const body::Skeleton& skeleton, const Avatar& avatar,
                                    const io::MotionClip& motion, const io::FaceClip& face);

// Writes the GLB of the avatar of data/avatar/ over `skeleton` (or of `avatar`) to `path` atomically: a
// temporary file beside it, renamed over it, so a failed write leaves any earlier file intact and no partial
// one. Throws coverbal::Error as glb_bytes does, or when the file cannot be written.
void write_glb(const std::filesystem::path& path, const body::Skeleton& skeleton,
               const io::MotionClip& motion, const io::FaceClip& face);
void write_glb(const std::filesystem::path& path, const body::Skeleton& skeleton, const Avatar& avatar,
               const io::MotionClip& motion, const io::FaceClip& face);

}  // namespace coverbal::avatar
