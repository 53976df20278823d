// The two halves of mdl_to_scene: geometry/materials, and animations/game data.
#pragma once

#include "core/scene.h"
#include "formats/mdl/compiled_model.h"

namespace gb::mdl_scene {

// Bones, meshes (with their body parts), materials, images, texture groups.
void add_geometry(const compiled::Model& model, Scene& scene);

// Animations, sequences, sequence groups, controllers, attachments, hitboxes, header values.
void add_game_data(const compiled::Model& model, Scene& scene);

} // namespace gb::mdl_scene
