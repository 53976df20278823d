// The glTF document while it is being built: a JSON tree for the small, varied parts
// (insertion-ordered, so the output bytes only depend on the order of the calls), plain
// records for the thousands of accessors, buffer views and animation channels a model with
// many sequences has (written as text directly: gltf_json_text.h), and the one binary buffer.
#pragma once

#include "core/scene.h"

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

// A PNG the container stores in the buffer (.glb) or beside the file (.gltf). `source` and
// `masked` say what to encode until `png` is filled (gltf_png.h: encode_pngs).
struct ImageFile {
  std::string file_name; // used for .gltf
  const Image* source = nullptr;
  bool masked = false;
  std::vector<uint8_t> png;
};

struct BufferView {
  size_t offset = 0; // in the buffer
  size_t length = 0;
  int target = 0; // 0 = none
};

struct Accessor {
  int view = 0;
  size_t offset = 0; // in the view
  int component_type = kFloat;
  size_t count = 0;
  const char* type = "SCALAR";
  std::vector<float> min, max; // empty: not written
};

// One LINEAR sampler and the channel that plays it (sampler i belongs to channel i).
struct AnimationChannel {
  int input = 0;  // accessor of key times
  int output = 0; // accessor of values
  int node = 0;
  const char* path = "translation";
};

struct AnimationEntry {
  std::string name;
  std::vector<AnimationChannel> channels;
  std::string extras; // JSON text of an object
};

// A top-level member already written as JSON text.
struct TextMember {
  std::string key;
  std::string json;
};

struct Document {
  Json root = Json::object(); // every top-level member but the ones below
  std::vector<TextMember> text_members;
  std::vector<Accessor> accessors;
  std::vector<BufferView> views;
  std::vector<AnimationEntry> animations;
  std::vector<uint8_t> bin;
  std::vector<ImageFile> images; // images[i] is root["images"][i]
};

// Appends `item` to root[key] (created on first use) and returns its index.
int append(Document& doc, const char* key, Json item);
// Appends `name` to extensionsUsed once.
void use_extension(Document& doc, const std::string& name);

// Copies bytes into the buffer (4-byte aligned) and adds a buffer view; target 0 = none.
int add_buffer_view(Document& doc, std::span<const uint8_t> bytes, int target);
// A buffer view that grows with every add_view_floats; ended by the next begin or
// add_buffer_view (glTF lets many accessors share one view: animations put all their keys in
// one instead of one view per channel).
int begin_buffer_view(Document& doc);
// Float accessor whose data is appended to the open view `view` (the last one begun).
int add_view_floats(Document& doc, int view, std::span<const float> values, int components,
                    const char* type, bool with_bounds);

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
