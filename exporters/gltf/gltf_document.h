// The glTF document while it is being built: the JSON tree (insertion-ordered, so the output
// bytes only depend on the order of the calls) and the one binary buffer.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

namespace gb::gltf {

using Json = nlohmann::ordered_json;

// Accessor component types and buffer view targets (glTF enums).
enum : int {
  kUnsignedByte = 5121,
  kUnsignedShort = 5123,
  kUnsignedInt = 5125,
  kFloat = 5126,
  kArrayBuffer = 34962,
  kElementArrayBuffer = 34963,
};

// A PNG the container stores in the buffer (.glb) or beside the file (.gltf).
struct ImageFile {
  std::string file_name; // used for .gltf
  std::vector<uint8_t> png;
};

struct Document {
  Json root = Json::object();
  std::vector<uint8_t> bin;
  std::vector<ImageFile> images; // images[i] is root["images"][i]
};

// Appends `item` to root[key] (created on first use) and returns its index.
int append(Document& doc, const char* key, Json item);
// Appends `name` to extensionsUsed once.
void use_extension(Document& doc, const std::string& name);

// Copies bytes into the buffer (4-byte aligned) and adds a buffer view; target 0 = none.
int add_buffer_view(Document& doc, std::span<const uint8_t> bytes, int target);

// Float accessors; `with_bounds` writes min/max (POSITION and animation inputs need them).
int add_scalars(Document& doc, const std::vector<float>& values, bool with_bounds);
int add_vec2(Document& doc, const std::vector<glm::vec2>& values, int target);
int add_vec3(Document& doc, const std::vector<glm::vec3>& values, int target, bool with_bounds);
int add_vec4(Document& doc, const std::vector<glm::vec4>& values, int target);
// 16 floats per matrix, column-major.
int add_mat4(Document& doc, const std::vector<float>& values);
// JOINTS_0: one joint per vertex, VEC4 of unsigned byte (or short above 255 joints).
int add_joints(Document& doc, const std::vector<uint16_t>& joints, bool wide);
// Triangle indices, unsigned short when every index fits.
int add_indices(Document& doc, const std::vector<uint32_t>& indices, uint32_t vertex_count);

} // namespace gb::gltf
