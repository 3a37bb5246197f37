#include "render/avatar_file.h"

#include "avatar/avatar.h"
#include "avatar/glb.h"
#include "production/model_parts.h"

namespace coverbal::render {

std::vector<std::uint8_t> avatar_glb(const Model& model) {
  const body::Skeleton& skeleton = model.parts().skeleton;
  io::MotionClip rest;
  rest.joint_count = skeleton.size();
  rest.local_rotations.assign(static_cast<std::size_t>(skeleton.size()), body::Quat::Identity());
  rest.root_translations.assign(1, body::Vec3::Zero());
  return avatar::glb_bytes(skeleton, avatar::build_avatar(skeleton), rest, io::FaceClip{});
}

}  // namespace coverbal::render
