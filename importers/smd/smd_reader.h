// SMD (Studiomdl Data, "version 1") reader. Follows the SDK guide's appendix and what studiomdl
// does (studiomdl-behaviour.md §6), accepting what real files hold: LF or CRLF, tabs, quoted
// names with spaces, texture names without image extension, several roots, missing bones in a
// time block, non-contiguous times, no final newline, Source-style weight links.
#pragma once

#include "core/scene.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace gb {

// The scene of one SMD file:
//  - bones: the `nodes` block in index order; rest = the pose the `skeleton` block gives each
//    bone (studiomdl's reference rule: the last values seen for a bone win; never listed = 0);
//  - meshes: one mesh (named after the file stem) when there are triangles, with bind_pose ==
//    the bones' rest poses; materials are created in order of first use;
//  - animations: one animation (named after the file stem) holding every time block, from the
//    lowest to the highest time; bones or whole frames missing from a time block take
//    position 0, rotation 0 (studiomdl's rule) and produce a warning.
//    Every bone is marked present (bone_present = 1): an SMD defines every bone in every
//    frame, the missing ones as zero; first_frame = the lowest time; fps = the default 30.
//  - a reference SMD (one `time 0`) therefore also yields a one-frame animation.
// Also accepted: keywords in any case, `//` comment lines, quoted texture lines, unquoted
// bone names; Source's `vertexanimation` block is skipped with a warning. Bone indices in
// `nodes` must count up from 0; unknown top-level keywords are errors.
// Throws gb::Error("file:line:column: what was expected") on malformed input.
struct SmdReadOptions {
  // Refused at the first triangle past this many (0: no limit), `limit_what` saying whose
  // limit it is: the compiler's limits are known before the mesh is built, so a file of
  // millions of triangles fails at its 20,001st instead of after gigabytes.
  size_t max_triangles = 0;
  std::string limit_what;
  // Triangles are read and checked but not kept (the mesh has none); `triangle_count`, when
  // given, receives how many there were (info prints the count, not the vertices).
  bool count_only = false;
  size_t* triangle_count = nullptr;
};

Scene parse_smd(std::string_view text, const std::string& file_name,
                const SmdReadOptions& options = {});
Scene read_smd(const std::filesystem::path& path, const SmdReadOptions& options = {});

} // namespace gb
