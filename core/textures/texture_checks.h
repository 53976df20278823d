// Checks shared by the texture transforms.
#pragma once

#include "core/scene.h"

namespace gb {

// Throws gb::Error naming the image unless it is Rgba8 with width*height*4 bytes and a
// positive size. `step` names the caller in the message.
void require_rgba8(const Image& image, const char* step);

} // namespace gb
