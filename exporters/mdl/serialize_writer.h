// Byte buffer used by serialize*.cpp: structs are zeroed, filled and memcpy'd into a buffer
// that only ever grows with zero bytes, so the output never holds uninitialised memory.
#pragma once

#include "formats/mdl/compiled_model.h"
#include "formats/mdl/mdl_layout.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace gb::serialize {

class ByteWriter {
public:
  size_t size() const { return bytes_.size(); }
  int32_t offset() const { return int32_t(bytes_.size()); }

  // Appends `count` zero bytes and returns where they start.
  size_t reserve(size_t count) {
    const size_t at = bytes_.size();
    bytes_.resize(at + count, '\0');
    return at;
  }
  template <class T> size_t append(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const size_t at = reserve(sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
    return at;
  }
  template <class T> void put_at(size_t at, const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  void append_bytes(const void* data, size_t count) {
    const size_t at = reserve(count);
    if (count) std::memcpy(bytes_.data() + at, data, count);
  }
  void align4() { reserve((4 - bytes_.size() % 4) % 4); }
  std::string take() { return std::move(bytes_); }

private:
  std::string bytes_;
};

// A zero-filled struct of the file layout.
template <class T> T zeroed() {
  static_assert(std::is_trivially_copyable_v<T>);
  T value;
  std::memset(&value, 0, sizeof(T));
  return value;
}

// Copies `name` into a fixed field leaving at least one NUL; throws gb::Error naming the
// string, what it is and the limit when it does not fit.
void copy_name(char* field, size_t field_size, const std::string& name, const std::string& what,
               const std::string& file);

inline mdl::Vec3 vec3(const glm::vec3& v) {
  return {v.x, v.y, v.z};
}

// Animation blocks of `sequence` (mstudioanim_t array, align, value streams, align) appended to
// `out`; returns the animindex (offset of the array in that file).
int32_t write_animation_block(ByteWriter& out, const compiled::Sequence& sequence,
                              size_t bone_count, const std::string& file);

// Body parts, models and their geometry (mdl-v10.md §14 step 6-7).
void write_body_parts(ByteWriter& out, const compiled::Model& model, mdl::Header& header,
                      const std::string& file);

// Texture descriptors, skin table and pixel blocks; fills the six texture fields of `header`.
void write_textures(ByteWriter& out, const compiled::Model& model, mdl::Header& header,
                    const std::string& file);

} // namespace gb::serialize
