// Which file each mesh, animation and texture of a scene is written to, and the names the QC
// uses for them (internal to goldbridge_export_qc). Names the scene already has are kept when
// they are safe, so that a QC read back names everything as before; the rest are sanitised
// and made unique (case ignored, since readers look files up ignoring case).
#pragma once

#include "core/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb::qcw {

struct FilePlan {
  Scene scene;    // the input with names replaced where needed (and placeholder images)
  std::string cd; // $cd: "./", or a folder nested deep enough that every `..` in a name lands
                  // inside the output folder
  std::vector<uint8_t> write_mesh;      // per mesh: referenced by a body part
  std::vector<uint8_t> write_animation; // per animation: referenced by a sequence, own file
  std::vector<std::filesystem::path> mesh_files;      // relative to the QC folder
  std::vector<std::filesystem::path> animation_files; // empty when it shares a mesh's file
  // Per image: the files (relative to the QC folder) that carry it.
  std::vector<std::vector<std::filesystem::path>> image_files;
  std::vector<std::string> renames; // names the compiler would refuse, and what they became
};

FilePlan plan_files(const Scene& scene);

// Bone, sequence and texture names the compiler accepts (unique, within their fields, no
// quotes or control bytes); returns "renamed <what> "old" to "new" ..." per change.
// (qc_compilable_names.cpp)
std::vector<std::string> make_names_compilable(Scene& scene);

// True when `name` can be written in quotes and used as a relative path component chain.
bool is_safe_name(const std::string& name);

} // namespace gb::qcw
