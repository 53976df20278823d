// Opens any input goldbridge reads as a neutral scene, choosing the importer by extension.
#pragma once

#include "core/scene.h"
#include "importers/image/picture_header.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace gb::cli {

// Lower-case extension with the dot, e.g. ".qc".
std::string extension_of(const std::filesystem::path& path);

struct LoadOptions {
  double metres_per_unit = 0.0254;  // glTF/FBX/OBJ metres -> Half-Life units (--scale)
  float fps = 30.0f;                // rate glTF/FBX animations are sampled at (--fps)
  UpAxis up = UpAxis::Y;            // up axis of glTF files (--up)
  bool allow_outside_files = false; // glTF/OBJ/FBX references outside the input's folder
  uint64_t max_pixels =
      kDefaultMaxModelPixels; // source textures of one model in all (--max-pixels)
  // Triangles one SMD mesh may have (the compiler's submodel limit when compiling; 0 = any):
  // refused as the SMD is read, before the mesh is built.
  size_t max_triangles_per_mesh = 0;
  // SMD only: triangles counted into this, not kept (info needs the count, not the vertices).
  size_t* triangle_count = nullptr;
};

// Throws gb::Error for unreadable or malformed input and for unsupported extensions. glTF,
// FBX and OBJ scenes come back converted to Half-Life units and axes (Z up, facing -Y in SMD
// terms, which the compiler turns to the engine's forward).
Scene load_scene(const std::filesystem::path& path, const LoadOptions& options = {});

// True for the formats of modern tools (glTF, FBX, OBJ...), whose scenes need
// prepare_for_goldsrc before they become a Half-Life model.
bool is_modern_format(const std::filesystem::path& path);

} // namespace gb::cli
