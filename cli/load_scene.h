// Opens any input goldbridge reads as a neutral scene, choosing the importer by extension.
#pragma once

#include "core/scene.h"

#include <filesystem>
#include <string>

namespace gb::cli {

// Lower-case extension with the dot, e.g. ".qc".
std::string extension_of(const std::filesystem::path& path);

// Throws gb::Error for unreadable or malformed input and for unsupported extensions.
Scene load_scene(const std::filesystem::path& path);

} // namespace gb::cli
