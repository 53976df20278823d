// A walk over a binary FBX's node records before libassimp sees them.
//
// Assimp 5.2.5 trusts the record lengths of a binary FBX: a property list length that points
// before its own start trips an ai_assert (the process ends); a huge one reads past the file.
// This walk checks every record against its parent and the file, and every property against
// its record, so that such a file is refused with the byte offset of the bad field. It checks
// structure only (what the records and properties say about their own size), not meaning.
#pragma once

#include <string>
#include <string_view>

namespace gb::assimp_in {

// Assimp's FBX parser recurses once per level of nodes, binary or ASCII.
constexpr int kMaxFbxDepth = 256;

// True when `bytes` start with the binary FBX magic ("Kaydara FBX Binary  \0").
bool is_binary_fbx(std::string_view bytes);

// Empty when every node record and property of the binary FBX `bytes` lies within its parent
// and the file; else "byte N: <what is wrong>" for the first bad field.
std::string binary_fbx_problem(std::string_view bytes);

// The same bound for text: empty when the `{` blocks of `bytes` (an ASCII FBX, comments and
// strings skipped) nest at most kMaxFbxDepth levels; else "byte N: ..." where they go deeper.
// (fbx_ascii_check.cpp)
std::string ascii_fbx_problem(std::string_view bytes);

} // namespace gb::assimp_in
