// A compiled model (read from .mdl) as the neutral scene, in the SMD frame (coordinates.md):
// bones at their defaults, one mesh per submodel posed in the bind pose (model space),
// counter-clockwise triangles, SMD-style uv (v up), one material + Indexed8 image per texture,
// one animation per sequence x blend with root bones un-turned by -90 degrees about Z, and the
// game data the file holds (sequences, body parts, skin families, controllers, attachments,
// hitboxes, eye position, boxes, flags).
#pragma once

#include "core/scene.h"
#include "formats/mdl/compiled_model.h"

namespace gb {

// `file_name`: the file the model was read from, named by messages (else the header's name).
Scene mdl_to_scene(const compiled::Model& model, const std::string& file_name = {});
// The same for a model that is not needed afterwards (read_mdl's result): its texture pixels,
// the largest part of most models, are moved into the images instead of copied.
Scene mdl_to_scene(compiled::Model&& model, const std::string& file_name = {});

} // namespace gb
