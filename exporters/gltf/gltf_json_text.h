// The document's JSON as text. The small, varied parts (nodes, meshes, materials) go through
// nlohmann; the accessors, buffer views and animations (thousands of records for a model with
// many sequences, most of the JSON) are written straight into the string, several times
// cheaper, and so are the text members (the scene with its game data extras).
#pragma once

#include "exporters/gltf/gltf_document.h"

#include <string>
#include <string_view>

namespace gb::gltf {

// Compact JSON of the whole document: root's members, the text members, then "accessors",
// "bufferViews", "animations" when they are not empty. Names from old models may hold bytes that
// are not UTF-8; they are replaced (U+FFFD) rather than failing the export.
std::string document_json(const Document& doc);
// The same appended to `out`, with room reserved for `room_after` more bytes (the .glb's binary
// chunk), so that neither the text nor the buffer is copied twice.
void append_document_json(const Document& doc, std::string& out, size_t room_after);

// The same JSON spread over lines, `indent` spaces per level (nlohmann's layout), for .gltf.
std::string indented_json(std::string_view compact, int indent);

} // namespace gb::gltf
