// A QC fragment: QC commands applied to a model converted from glTF, FBX or OBJ, so that an
// artist can add what those formats cannot say. `$sequence NAME ANIMATION [options]` names
// the model's own animations (by sequence or animation name) instead of SMD files and adds
// activities, events, motion extraction (LX LY LZ...), loop or fps to the sequence the
// conversion made of it (or a new one); $attachment, $hbox, $controller, $eyeposition,
// $bbox, $cbox, $flags, $texrendermode, $texturegroup... work as in a QC. Reference meshes
// ($body, $bodygroup) cannot be added.
#pragma once

#include "core/file_source.h"
#include "core/scene.h"

#include <filesystem>

namespace gb {

// Throws gb::Error("file:line:column: what") for malformed commands, names the model does not
// have, and $body/$bodygroup. Warnings go to scene.warnings.
void apply_qc_fragment(Scene& scene, const std::filesystem::path& fragment,
                       const FileSource* files = nullptr);

} // namespace gb
