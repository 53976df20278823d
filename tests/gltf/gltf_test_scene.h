// A small hand-built scene in the HL frame exercising every part of the glTF writer: two
// bones, a textured quad with a masked material, two skin families, a second mesh authored
// in another bind pose, one body part with two submodels, an attachment, and one 5-frame
// sequence with LX motion.
#pragma once

#include "core/scene.h"

namespace gb::test {

Scene gltf_test_scene();

} // namespace gb::test
