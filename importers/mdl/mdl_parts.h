// The parts of the MDL reader, one per group of structures; each reads plain structs through
// Bytes (mdl_bytes.h) and fills its part of the compiled model.
#pragma once

#include "formats/mdl/compiled_model.h"
#include "formats/mdl/mdl_layout.h"
#include "importers/mdl/mdl_bytes.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gb::mdl_read {

// Position of a header field, for Field{...}.
#define GB_HEADER_FIELD(name)                                                                      \
  ::gb::mdl_read::Field {                                                                          \
#name, int64_t(offsetof(::gb::mdl::Header, name))                                              \
  }

// Bytes::check_finite for one stored vector.
inline void check_finite(const Bytes& file, int64_t at, const mdl::Vec3& v,
                         const std::string& what) {
  const float xyz[3] = {v.x, v.y, v.z};
  file.check_finite(at, xyz, what);
}

// The header of an IDST file after ident, version and length were checked.
mdl::Header read_studio_header(const Bytes& file);

// Bones (parents checked to precede their children), controllers, hitboxes, attachments.
void read_skeleton(const Bytes& file, const mdl::Header& header, compiled::Model& model);

// Sequences with events, pivots and animation streams (from `group_files[g]` for group g >= 1,
// nullptr = missing), sequence groups and the transition table.
void read_sequences(const Bytes& file, const mdl::Header& header,
                    const std::vector<const Bytes*>& group_files, compiled::Model& model);

// Body parts, models, vertices, normals, meshes and their triangle commands; mesh skin slots
// are checked against model.skin_ref_count when a skin table was read (call read_textures first).
void read_geometry(const Bytes& file, const mdl::Header& header, compiled::Model& model);

// Textures with pixels and palettes, and the skin table, from the file that holds them.
void read_textures(const Bytes& file, const mdl::Header& header, compiled::Model& model);

} // namespace gb::mdl_read
