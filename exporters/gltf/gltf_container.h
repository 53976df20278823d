// Puts a finished document on disk: one .glb (JSON chunk + BIN chunk holding the buffer and
// the PNGs), or a .gltf with "<stem>.bin" and "<stem>_<n>_<image>.png" beside it. Every file
// is written atomically; the JSON is written last, so it never names a file not yet there.
#pragma once

#include "exporters/gltf/gltf_document.h"

#include <filesystem>

namespace gb::gltf {

void write_glb(Document& doc, const std::filesystem::path& output);
void write_gltf_files(Document& doc, const std::filesystem::path& output);

} // namespace gb::gltf
