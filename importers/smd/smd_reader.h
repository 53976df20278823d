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
Scene parse_smd(std::string_view text, const std::string& file_name);
Scene read_smd(const std::filesystem::path& path);

} // namespace gb
