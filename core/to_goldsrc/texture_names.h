// Texture names as the engine and studiomdl want them: the MDL stores each in a 64-byte
// field, studiomdl finds textures by the name in the SMD, and only 8-bit .bmp files exist in
// a QC project. Materials are renamed "<safe material name>.bmp", unique; a material whose
// image is already an 8-bit texture named *.bmp (a Half-Life model's, or a BMP) keeps its name.
#pragma once

#include "core/scene.h"

namespace gb {

void name_textures_for_goldsrc(Scene& scene);

} // namespace gb
