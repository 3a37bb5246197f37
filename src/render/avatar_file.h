// The avatar on its own, for a viewer that animates it live (coverbal serve's /avatar.glb): the GLB of the
// model's avatar over its skeleton in the rest pose — one frame, no face weights — so that a client setting
// the joints' local rotations, the root's translation and the morph-target weights of /stream moves it.
#pragma once

#include <coverbal/model.h>

#include <cstdint>
#include <vector>

namespace coverbal::render {

std::vector<std::uint8_t> avatar_glb(const Model& model);

}  // namespace coverbal::render
