// The nesting depth of a glTF's JSON, measured before tinygltf parses it: tinygltf turns
// `extras` and `extensions` into values recursively, once per level, so a document nested
// 20,000 levels deep overflowed the stack (SIGSEGV) and ended the process, or a whole batch.
#include "core/error.h"
#include "core/files.h"
#include "importers/gltf/gltf_internal.h"

#include <cstring>

namespace gb::gltf_in {
namespace {

// Real glTF needs a few dozen levels (extras included); thousands parse but cost stack.
constexpr int kMaxJsonDepth = 256;

// The byte where `json` first opens a level deeper than kMaxJsonDepth, or -1. String contents
// (and the escapes in them) never count.
int64_t too_deep_at(std::string_view json) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) return int64_t(i);
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
  return -1;
}

// The JSON of a .gltf, or of a .glb's first chunk (12-byte header, then the chunk's u32
// length and type): `offset` is where it starts in the file. A GLB whose header is damaged
// is left to tinygltf, which names what is wrong.
std::string_view json_part(std::string_view bytes, size_t& offset) {
  offset = 0;
  if (bytes.size() < 4 || std::memcmp(bytes.data(), "glTF", 4) != 0) return bytes;
  if (bytes.size() < 20) return {};
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  offset = 20;
  return bytes.substr(20, length);
}

} // namespace

void check_json_depth(std::string_view bytes, const Context& ctx) {
  size_t offset = 0;
  const std::string_view json = json_part(bytes, offset);
  const int64_t at = too_deep_at(json);
  if (at >= 0)
    fail_at_byte(ctx.file, int64_t(offset) + at,
                 "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                     " levels (no glTF needs that many; a hostile or damaged file)");
}

} // namespace gb::gltf_in
