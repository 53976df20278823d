#include "exporters/gltf/gltf_document.h"

#include <algorithm>
#include <cstring>

namespace gb::gltf {
namespace {

template <typename T> std::span<const uint8_t> bytes_of(const std::vector<T>& values) {
  return {reinterpret_cast<const uint8_t*>(values.data()), values.size() * sizeof(T)};
}

// Component-wise min/max of `count` elements of `components` floats.
void set_bounds(Accessor& accessor, const float* data, size_t count, int components) {
  accessor.min.assign(data, data + components);
  accessor.max.assign(data, data + components);
  for (size_t i = 1; i < count; ++i) {
    for (int c = 0; c < components; ++c) {
      accessor.min[size_t(c)] = std::min(accessor.min[size_t(c)], data[i * components + c]);
      accessor.max[size_t(c)] = std::max(accessor.max[size_t(c)], data[i * components + c]);
    }
  }
}

int add_accessor(Document& doc, std::span<const uint8_t> bytes, int target, int component_type,
                 size_t count, const char* type) {
  Accessor accessor;
  accessor.view = add_buffer_view(doc, bytes, target);
  accessor.component_type = component_type;
  accessor.count = count;
  accessor.type = type;
  doc.accessors.push_back(std::move(accessor));
  return int(doc.accessors.size()) - 1;
}

int add_floats(Document& doc, const float* data, size_t count, int components, const char* type,
               int target, bool with_bounds) {
  std::span<const uint8_t> bytes{reinterpret_cast<const uint8_t*>(data),
                                 count * size_t(components) * sizeof(float)};
  int index = add_accessor(doc, bytes, target, kFloat, count, type);
  if (with_bounds && count > 0) set_bounds(doc.accessors[size_t(index)], data, count, components);
  return index;
}

} // namespace

int append(Document& doc, const char* key, Json item) {
  Json& array = doc.root[key];
  if (array.is_null()) array = Json::array();
  array.push_back(std::move(item));
  return int(array.size()) - 1;
}

void use_extension(Document& doc, const std::string& name) {
  Json& used = doc.root["extensionsUsed"];
  if (used.is_null()) used = Json::array();
  if (std::find(used.begin(), used.end(), name) == used.end()) used.push_back(name);
}

int begin_buffer_view(Document& doc) {
  doc.bin.resize((doc.bin.size() + 3) & ~size_t(3), 0);
  doc.views.push_back(BufferView{doc.bin.size(), 0, 0});
  return int(doc.views.size()) - 1;
}

int add_buffer_view(Document& doc, std::span<const uint8_t> bytes, int target) {
  const int view = begin_buffer_view(doc);
  doc.views.back().length = bytes.size();
  doc.views.back().target = target;
  doc.bin.insert(doc.bin.end(), bytes.begin(), bytes.end());
  return view;
}

int add_view_floats(Document& doc, int view, std::span<const float> values, int components,
                    const char* type, bool with_bounds) {
  BufferView& open = doc.views[size_t(view)];
  Accessor accessor;
  accessor.view = view;
  accessor.offset = open.length; // floats only: stays 4-byte aligned
  accessor.count = values.size() / size_t(components);
  accessor.type = type;
  if (with_bounds && accessor.count > 0)
    set_bounds(accessor, values.data(), accessor.count, components);
  const auto* bytes = reinterpret_cast<const uint8_t*>(values.data());
  doc.bin.insert(doc.bin.end(), bytes, bytes + values.size_bytes());
  open.length += values.size_bytes();
  doc.accessors.push_back(std::move(accessor));
  return int(doc.accessors.size()) - 1;
}

int add_scalars(Document& doc, const std::vector<float>& values, bool with_bounds) {
  return add_floats(doc, values.data(), values.size(), 1, "SCALAR", 0, with_bounds);
}

int add_vec2(Document& doc, const std::vector<glm::vec2>& values, int target) {
  return add_floats(doc, reinterpret_cast<const float*>(values.data()), values.size(), 2, "VEC2",
                    target, false);
}

int add_vec3(Document& doc, const std::vector<glm::vec3>& values, int target, bool with_bounds) {
  return add_floats(doc, reinterpret_cast<const float*>(values.data()), values.size(), 3, "VEC3",
                    target, with_bounds);
}

int add_vec4(Document& doc, const std::vector<glm::vec4>& values, int target) {
  return add_floats(doc, reinterpret_cast<const float*>(values.data()), values.size(), 4, "VEC4",
                    target, false);
}

int add_mat4(Document& doc, const std::vector<float>& values) {
  return add_floats(doc, values.data(), values.size() / 16, 16, "MAT4", 0, false);
}

int add_joints(Document& doc, const std::vector<uint16_t>& joints, bool wide) {
  if (wide) {
    std::vector<uint16_t> packed(joints.size() * 4, 0);
    for (size_t i = 0; i < joints.size(); ++i) packed[i * 4] = joints[i];
    return add_accessor(doc, bytes_of(packed), kArrayBuffer, kUnsignedShort, joints.size(), "VEC4");
  }
  std::vector<uint8_t> packed(joints.size() * 4, 0);
  for (size_t i = 0; i < joints.size(); ++i) packed[i * 4] = uint8_t(joints[i]);
  return add_accessor(doc, bytes_of(packed), kArrayBuffer, kUnsignedByte, joints.size(), "VEC4");
}

int add_indices(Document& doc, const std::vector<uint32_t>& indices, uint32_t vertex_count) {
  if (vertex_count <= 65535) {
    std::vector<uint16_t> narrow(indices.begin(), indices.end());
    return add_accessor(doc, bytes_of(narrow), kElementArrayBuffer, kUnsignedShort, narrow.size(),
                        "SCALAR");
  }
  return add_accessor(doc, bytes_of(indices), kElementArrayBuffer, kUnsignedInt, indices.size(),
                      "SCALAR");
}

} // namespace gb::gltf
