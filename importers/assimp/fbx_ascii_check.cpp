// The `{` nesting of an ASCII FBX, measured before libassimp sees the file: Assimp's FBX
// parser recurses once per level, so a file nested tens of thousands of levels deep would
// overflow its stack (the child import turns that into a refusal, but only after a crash).
#include "importers/assimp/fbx_binary_check.h"

namespace gb::assimp_in {

std::string ascii_fbx_problem(std::string_view bytes) {
  int depth = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    const char c = bytes[i];
    if (c == ';') { // a comment, to the end of the line
      while (i < bytes.size() && bytes[i] != '\n' && bytes[i] != '\r') ++i;
    } else if (c == '"') { // ASCII FBX strings have no escapes: they end at the next quote
      const size_t close = bytes.find('"', i + 1);
      if (close == std::string_view::npos) return {}; // Assimp names the unterminated string
      i = close;
    } else if (c == '{') {
      if (++depth > kMaxFbxDepth)
        return "byte " + std::to_string(i) + ": nodes nested deeper than " +
               std::to_string(kMaxFbxDepth) + " levels";
    } else if (c == '}' && depth > 0) {
      --depth;
    }
  }
  return {};
}

} // namespace gb::assimp_in
