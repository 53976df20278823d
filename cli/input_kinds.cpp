#include "cli/input_kinds.h"

#include "core/error.h"
#include "core/files.h"
#include "core/strings.h"
#include "importers/assimp/fbx_binary_check.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/smd/smd_reader.h"

#include <cstring>
#include <mutex>

namespace gb::cli {

namespace {

// Enough for a text file's first line and its encoding, and for every binary header here.
constexpr size_t kHeadBytes = 4096;

uint32_t u32_at(std::string_view bytes, size_t at) {
  uint32_t value = 0;
  if (at + 4 <= bytes.size()) std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

std::string plural_bytes(uint64_t count) {
  return std::to_string(count) + (count == 1 ? " byte" : " bytes");
}

// The message is the reader's own, run on the first bytes: too small, or the wrong ident or
// version. Sequence group files (IDSQ) are .mdl files too; read as the main model, their
// reader says what they are.
void check_mdl(std::string_view head, uint64_t size, const std::string& name) {
  if (head.size() < 8 || (head.compare(0, 8, std::string_view("IDST\x0A\0\0\0", 8)) != 0 &&
                          head.compare(0, 8, std::string_view("IDSQ\x0A\0\0\0", 8)) != 0))
    parse_mdl(head, {}, {}, name); // throws
  // Both headers give the file's length at byte 72, which the reader checks the same way.
  const uint32_t length = u32_at(head, 72);
  if (head.size() >= 76 && (length < 76 || length > size))
    fail_at_byte(name, 72,
                 "length = " + std::to_string(int32_t(length)) + " but the file has " +
                     plural_bytes(size) + " (truncated or not a model)");
}

// Text of an 8-bit encoding: no UTF-16, no NUL byte (the QC reader's own rule).
void check_text(std::string_view head, uint64_t, const std::string& name) {
  if (const std::string problem = text_encoding_problem(head); !problem.empty())
    fail_in_file(name, problem);
}

// Where the first line that is neither blank nor a `//` comment ends (or where `head` cuts
// it, when enough of its first word is there), after a UTF-8 byte order mark: npos when
// `head` does not tell.
size_t first_content_line_end(std::string_view head, bool whole_file, size_t* start) {
  size_t at = head.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (at < head.size()) {
    size_t end = head.find('\n', at);
    const bool cut = end == std::string_view::npos && !whole_file;
    if (end == std::string_view::npos) end = head.size();
    const size_t first = head.find_first_not_of(" \t\r", at);
    if (first < end && head.compare(first, 2, "//") != 0) {
      if (cut && end - first < 8) return std::string_view::npos;
      *start = first;
      return end;
    }
    if (cut) return std::string_view::npos;
    at = end + 1;
  }
  return std::string_view::npos;
}

// An SMD starts with its `version` line (anything else is refused at that line by the
// reader) and is text.
void check_smd(std::string_view head, uint64_t size, const std::string& name) {
  size_t start = 0;
  const size_t end = first_content_line_end(head, head.size() == size, &start);
  if (end != std::string_view::npos) {
    const std::string_view word = head.substr(start, std::min<size_t>(end, start + 8) - start);
    if (to_lower_ascii(std::string(word)).rfind("version", 0) != 0 ||
        (word.size() > 7 && uint8_t(word[7]) > ' '))
      parse_smd(head.substr(0, end), name); // throws at that line
  }
  check_text(head, size, name);
}

// Binary glTF: "glTF", version 2, then the total length, which must fit in the file and hold
// at least the header and one chunk header.
void check_glb(std::string_view head, uint64_t size, const std::string& name) {
  if (head.size() < 12 || head.compare(0, 4, "glTF") != 0)
    fail_at_byte(name, 0,
                 head.size() < 12 ? "too small for a binary glTF header (" +
                                        plural_bytes(head.size()) + ", it needs 12)"
                                  : "not a binary glTF (no 'glTF' magic)");
  if (const uint32_t version = u32_at(head, 4); version != 2)
    fail_at_byte(name, 4,
                 "binary glTF version " + std::to_string(version) + "; goldbridge reads version 2");
  const uint32_t length = u32_at(head, 8);
  if (length < 20 || length > size)
    fail_at_byte(name, 8,
                 "length = " + std::to_string(length) + " but the file has " + plural_bytes(size) +
                     (length < 20 ? " (a header and a chunk need 20)" : " (truncated)"));
}

// glTF JSON: an object, after an optional UTF-8 byte order mark and blanks.
void check_gltf(std::string_view head, uint64_t size, const std::string& name) {
  const size_t start = head.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  const size_t first = head.find_first_not_of(" \t\r\n", start);
  if (first == std::string_view::npos) {
    if (head.size() == size) fail_at_byte(name, int64_t(size), "no JSON in the file (empty)");
    return; // only blanks so far: the reader tells
  }
  if (head[first] != '{')
    fail_at_byte(name, int64_t(first),
                 "not glTF JSON (it starts with " +
                     escape_control_characters(std::string(1, head[first])) + ", not '{')");
  check_text(head, size, name);
}

// BMP: "BM", an info header of at least 12 bytes (OS/2's; the Half-Life texture reader wants
// 40 and says so) that fits in the file, and pixels that start inside it.
void check_bmp(std::string_view head, uint64_t size, const std::string& name) {
  if (head.size() < 2 || head[0] != 'B' || head[1] != 'M')
    fail_at_byte(name, 0, "not a BMP file (no 'BM' magic)");
  if (head.size() < 18)
    fail_at_byte(name, int64_t(head.size()),
                 "truncated file header: needs 18 bytes, the file has " + plural_bytes(size));
  if (const uint32_t info = u32_at(head, 14); info < 12 || info > size - 14)
    fail_at_byte(name, 14,
                 "info header of " + plural_bytes(info) + " in a file of " + plural_bytes(size) +
                     " (a BMP's has 12 to 124)");
  if (const uint32_t pixels = u32_at(head, 10); pixels > size)
    fail_at_byte(name, 10,
                 "the pixels start at byte " + std::to_string(pixels) +
                     ", past the end of the file of " + plural_bytes(size));
}

// Text for Assimp, which also reads UTF-16 with a byte order mark (converted before parsing).
void check_assimp_text(std::string_view head, uint64_t size, const std::string& name) {
  if (head.starts_with("\xFF\xFE") || head.starts_with("\xFE\xFF")) return;
  check_text(head, size, name);
}

// The first record of a binary FBX (its walker checks every record later, once the file is
// read): after the 27-byte header, its end offset (u64 from version 7500 on) must lie past it
// and inside the file; a null record there is a file of no objects.
void check_first_fbx_record(std::string_view head, uint64_t size, const std::string& name) {
  constexpr size_t kHeader = 27;
  if (head.size() < kHeader + 4)
    fail_at_byte(name, int64_t(head.size()),
                 "truncated binary FBX: " + plural_bytes(size) + ", no first record");
  uint64_t end = u32_at(head, kHeader);
  if (u32_at(head, 23) >= 7500 && head.size() >= kHeader + 8)
    end |= uint64_t(u32_at(head, kHeader + 4)) << 32;
  if (end <= kHeader || end > size)
    fail_at_byte(name, kHeader,
                 "the first record ends at byte " + std::to_string(end) +
                     ", not inside the file of " + plural_bytes(size) +
                     (end == 0 ? " (no objects)" : ""));
}

// Binary FBX or text (ASCII FBX).
void check_fbx(std::string_view head, uint64_t size, const std::string& name) {
  if (assimp_in::is_binary_fbx(head)) return check_first_fbx_record(head, size, name);
  if (head.starts_with("\xFF\xFE") || head.starts_with("\xFE\xFF")) return;
  if (const std::string problem = text_encoding_problem(head); !problem.empty())
    fail_in_file(name, problem + "; neither text (ASCII FBX) nor a binary FBX (no 'Kaydara FBX "
                                 "Binary' magic at byte 0)");
}

// PNG and JPEG by their signatures; a texture named for one and holding the other, or another
// picture format the decoder reads, is no damage.
void check_picture(std::string_view head, uint64_t, const std::string& name) {
  static constexpr std::string_view kSignatures[] = {{"\x89PNG\r\n\x1A\n", 8},
                                                     {"\xFF\xD8\xFF", 3},
                                                     {"GIF8", 4},
                                                     {"BM", 2},
                                                     {"RIFF", 4},
                                                     {"II*\0", 4},
                                                     {"MM\0*", 4},
                                                     {"DDS ", 4}};
  for (std::string_view signature : kSignatures)
    if (head.starts_with(signature)) return;
  fail_at_byte(name, 0, "not a PNG or JPEG image (no signature of a picture format)");
}

// TGA has no magic: its header's colour map type, image type and size must make sense.
void check_tga(std::string_view head, uint64_t size, const std::string& name) {
  if (head.size() < 18)
    fail_at_byte(name, int64_t(head.size()),
                 "too small for a TGA header (" + plural_bytes(size) + ", it needs 18)");
  const auto byte = [&](size_t at) { return uint8_t(head[at]); };
  if (byte(1) > 1)
    fail_at_byte(name, 1, "not a TGA image (colour map type " + std::to_string(byte(1)) + ")");
  const uint8_t type = byte(2);
  if (type == 0 || (type > 3 && type < 9) || type > 11)
    fail_at_byte(name, 2, "not a TGA image (image type " + std::to_string(type) + ")");
  if ((byte(12) | byte(13)) == 0 || (byte(14) | byte(15)) == 0)
    fail_at_byte(name, 12, "TGA image of width or height 0");
}

void install_checks() {
  set_kind_check(".mdl", 76, check_mdl);
  set_kind_check(".smd", kHeadBytes, check_smd);
  set_kind_check(".glb", 12, check_glb);
  set_kind_check(".gltf", kHeadBytes, check_gltf);
  set_kind_check(".bmp", 18, check_bmp);
  set_kind_check(".fbx", kHeadBytes, check_fbx);
  for (const char* text : {".qc", ".qci"}) set_kind_check(text, kHeadBytes, check_text);
  for (const char* text : {".obj", ".mtl"}) set_kind_check(text, kHeadBytes, check_assimp_text);
  for (const char* picture : {".png", ".jpg", ".jpeg"}) set_kind_check(picture, 8, check_picture);
  set_kind_check(".tga", 18, check_tga);
}

} // namespace

void install_input_kind_checks() {
  static std::once_flag once;
  std::call_once(once, install_checks);
}

} // namespace gb::cli
