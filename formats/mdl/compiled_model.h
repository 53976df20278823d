// The compiled model: everything the .mdl files will hold, in engine terms and engine order,
// but still as plain vectors. Compilation (scene -> CompiledModel) and serialisation
// (CompiledModel -> bytes of name.mdl, nameT.mdl, nameNN.mdl) are separate steps.
//
// Frames of reference: bone defaults are in the SMD frame (as studiomdl stores them); sequence
// root poses include the 90 degree turn (coordinates.md §4); vertices and normals are bone-local.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace gb::compiled {

struct Bone {
  std::string name;
  int parent = -1;
  std::array<int, 6> controller{-1, -1, -1, -1, -1, -1}; // index into Model::controllers
  std::array<float, 6> value{};                          // default pose X Y Z XR YR ZR
  std::array<float, 6> scale{};                          // quantisation step per channel
  int scene_bone = -1; // the Scene::bones entry it came from (diagnostics, tests)
};

struct Controller {
  int bone = 0;
  uint32_t type = 0; // motion bit | RLOOP
  float start = 0.0f, end = 0.0f;
  int index = 0; // channel 0..3, 4 = mouth
};

struct Hitbox {
  int bone = 0;
  int group = 0;
  glm::vec3 min{0.0f}, max{0.0f};
};

struct Attachment {
  std::string name;
  int bone = 0;
  glm::vec3 origin{0.0f};
};

struct Event {
  int frame = 0; // relative to the sequence's first frame
  int event = 0;
  std::string options;
};

struct Pivot {
  glm::vec3 origin{0.0f};
  int start = 0, end = 0;
};

// One bone's animation in one blend: per channel the run-length stream (mdl-v10.md §13) as
// raw 16-bit items; an empty stream means "constant, equal to the bone default".
struct BoneAnimation {
  std::array<std::vector<uint16_t>, 6> channels;
};

struct Sequence {
  std::string name;
  float fps = 30.0f;
  int32_t flags = 0; // LOOPING
  int activity = 0, activity_weight = 0;
  std::vector<Event> events;
  std::vector<Pivot> pivots;
  int frame_count = 1;
  uint32_t motion_type = 0;
  int motion_bone = 0;
  glm::vec3 linear_movement{0.0f};
  glm::vec3 bbmin{0.0f}, bbmax{0.0f};
  std::array<int32_t, 2> blend_type{};
  std::array<float, 2> blend_start{0.0f, 0.0f};
  std::array<float, 2> blend_end{1.0f, 0.0f};
  int group = 0;
  int entry_node = 0, exit_node = 0, node_flags = 0;
  // blends[b][bone]: numblends x numbones entries.
  std::vector<std::vector<BoneAnimation>> blends;
};

struct SequenceGroup {
  std::string label; // "default" for group 0
  std::string name;  // "models\\<base>NN.mdl" for groups >= 1, empty for group 0
};

struct TriangleCommand {
  bool fan = false; // strip when false
  struct Corner {
    int16_t vertex, normal, s, t;
  };
  std::vector<Corner> corners;
};

struct Mesh {
  int skin_ref = 0;
  int triangle_count = 0;
  int normal_count = 0;
  std::vector<TriangleCommand> commands; // terminated by a 0 count when written
};

struct SubModel {
  std::string name; // "blank" for an empty alternative
  std::vector<uint8_t> vertex_bones;
  std::vector<glm::vec3> vertices; // bone-local
  std::vector<uint8_t> normal_bones;
  std::vector<glm::vec3> normals; // bone-local, grouped by mesh in mesh order
  std::vector<Mesh> meshes;
};

struct BodyPart {
  std::string name;
  int base = 1;
  std::vector<SubModel> models;
};

struct Texture {
  std::string name;
  int32_t flags = 0;
  int width = 0, height = 0;
  std::vector<uint8_t> pixels; // width * height indices, top row first
  std::array<uint8_t, 768> palette{};
};

struct Model {
  std::string name; // header name, e.g. "models/strooper.mdl" (<= 63 bytes)
  glm::vec3 eye_position{0.0f};
  glm::vec3 min{0.0f}, max{0.0f};     // $bbox
  glm::vec3 bbmin{0.0f}, bbmax{0.0f}; // $cbox
  int32_t flags = 0;
  std::vector<Bone> bones;
  std::vector<Controller> controllers;
  std::vector<Hitbox> hitboxes;
  std::vector<Sequence> sequences;
  std::vector<SequenceGroup> sequence_groups; // at least "default"
  int transition_nodes = 0;
  std::vector<uint8_t> transitions; // nodes x nodes
  std::vector<BodyPart> body_parts;
  std::vector<Attachment> attachments;
  std::vector<Texture> textures;
  int skin_ref_count = 0;
  std::vector<std::vector<int16_t>> skin_families; // [family][skinref] -> texture
  bool external_textures = false;
};

} // namespace gb::compiled
