// The binary FBX layout (version 7.x), as Blender's and Autodesk's public notes describe it:
//   header: 21-byte magic, 0x1A 0x00, u32 version
//   record: end offset, property count, property list length (u32 each below version 7500,
//           u64 from 7500 on), u8 name length, name, properties, child records, and a null
//           record (all fields zero) closing the children when there are any
//   property: one type byte; Y C I F D L are 2 1 4 4 8 8 bytes; S and R a u32 length and
//           the bytes; f d l i b c arrays a u32 count, u32 encoding (0 raw, 1 zlib), u32 byte
//           length and the bytes (raw: count x element size exactly).
#include "importers/assimp/fbx_binary_check.h"

#include <cstdint>
#include <cstring>

namespace gb::assimp_in {
namespace {

constexpr std::string_view fbx_magic{"Kaydara FBX Binary  \0", 21};
constexpr size_t header_size = 27;
constexpr int max_depth = kMaxFbxDepth;

struct Walk {
  std::string_view bytes;
  bool wide = false; // 64-bit record fields (version 7500 and later)
  std::string problem;

  bool fail(uint64_t at, const std::string& what) {
    problem = "byte " + std::to_string(at) + ": " + what;
    return false;
  }
  uint64_t read(uint64_t at, size_t size) const {
    uint64_t value = 0;
    std::memcpy(&value, bytes.data() + at, size); // little-endian, as x86 and the file are
    return value;
  }
  bool record(uint64_t at, uint64_t end, int depth, uint64_t& next, bool& null_record);
  bool properties(uint64_t at, uint64_t count, uint64_t end);
  bool records(uint64_t at, uint64_t end, int depth, bool top);
};

size_t scalar_size(char type) {
  switch (type) {
  case 'C':
    return 1;
  case 'Y':
    return 2;
  case 'I':
  case 'F':
    return 4;
  case 'D':
  case 'L':
    return 8;
  default:
    return 0;
  }
}

size_t array_element_size(char type) {
  switch (type) {
  case 'b':
  case 'c': // written by some exporters for byte arrays too (Assimp reads it like 'b')
    return 1;
  case 'i':
  case 'f':
    return 4;
  case 'l':
  case 'd':
    return 8;
  default:
    return 0;
  }
}

bool Walk::properties(uint64_t at, uint64_t count, uint64_t end) {
  for (uint64_t i = 0; i < count; ++i) {
    if (at >= end) return fail(at, "property " + std::to_string(i) + " lies past its record");
    const char type = bytes[at];
    const uint64_t start = at++;
    if (const size_t size = scalar_size(type)) {
      at += size;
    } else if (type == 'S' || type == 'R') {
      if (end - at < 4) return fail(start, "string property cut off");
      at += 4 + read(at, 4);
    } else if (const size_t element = array_element_size(type)) {
      if (end - at < 12) return fail(start, "array property cut off");
      const uint64_t length = read(at, 4), encoding = read(at + 4, 4), stored = read(at + 8, 4);
      if (encoding > 1) return fail(at + 4, "array encoding " + std::to_string(encoding));
      if (encoding == 0 && stored != length * element)
        return fail(at + 8, "raw array of " + std::to_string(length) + " elements stored in " +
                                std::to_string(stored) + " bytes");
      at += 12 + stored;
    } else {
      return fail(start, "unknown property type " + std::to_string(uint8_t(type)));
    }
    if (at > end) return fail(start, "property runs past its record's property list");
  }
  if (at != end) return fail(at, "property list length does not match its properties");
  return true;
}

// The record at `at`, inside a parent ending at `end`.
bool Walk::record(uint64_t at, uint64_t end, int depth, uint64_t& next, bool& null_record) {
  const size_t field = wide ? 8 : 4;
  const uint64_t fixed = 3 * field + 1;
  if (end - at < fixed) return fail(at, "node record cut off");
  const uint64_t record_end = read(at, field), count = read(at + field, field),
                 list_length = read(at + 2 * field, field);
  const uint64_t name_length = uint8_t(bytes[at + 3 * field]);
  null_record = record_end == 0 && count == 0 && list_length == 0 && name_length == 0;
  if (null_record) {
    next = at + fixed;
    return true;
  }
  const uint64_t list = at + fixed + name_length;
  if (record_end <= at || record_end > end)
    return fail(at, "node end offset " + std::to_string(record_end) + " outside " +
                        std::to_string(at) + ".." + std::to_string(end));
  if (list > record_end) return fail(at + 3 * field, "node name runs past the node's end");
  if (list_length > record_end - list)
    return fail(at + 2 * field, "property list length " + std::to_string(list_length) +
                                    " runs past the node's end");
  if (count > list_length) return fail(at + field, "more properties than property bytes");
  if (!properties(list, count, list + list_length)) return false;
  next = record_end;
  const uint64_t children = list + list_length;
  if (children == record_end) return true;
  if (depth >= max_depth) return fail(at, "nodes nested deeper than " + std::to_string(max_depth));
  return records(children, record_end, depth + 1, false);
}

// Records from `at` up to `end`. Children end with a null record; the top level ends with a
// null record too, followed by the footer (which is not walked).
bool Walk::records(uint64_t at, uint64_t end, int depth, bool top) {
  for (;;) {
    if (at == end && !top) return fail(at, "child nodes without their closing null record");
    uint64_t next = 0;
    bool null_record = false;
    if (!record(at, end, depth, next, null_record)) return false;
    if (null_record) return top || next == end || fail(at, "null record before the node's end");
    at = next;
    if (top && end - at < (wide ? 25u : 13u)) return true; // a file without the closing record
  }
}

} // namespace

bool is_binary_fbx(std::string_view bytes) {
  return bytes.size() >= fbx_magic.size() && bytes.substr(0, fbx_magic.size()) == fbx_magic;
}

std::string binary_fbx_problem(std::string_view bytes) {
  Walk walk{bytes, false, {}};
  if (bytes.size() < header_size) return "byte 0: binary FBX header cut off";
  walk.wide = walk.read(23, 4) >= 7500;
  walk.records(header_size, bytes.size(), 0, true);
  return walk.problem;
}

} // namespace gb::assimp_in
