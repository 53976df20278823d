// The neutral scene: plain data shared by every importer, transform and exporter.
// It knows no file format. Conventions (see ../shared/docs/coordinates.md):
//  - Rotations are Euler angles in radians, R = Rz(z) * Ry(y) * Rx(x) (column vectors), the
//    convention of SMD, studiomdl and the engine. Kept as Euler so that SMD round trips are
//    bit-exact; core/math.h converts to quaternions and matrices.
//  - Texture coordinates are SMD-style: u to the right, v growing upward (v = 0 is the bottom
//    row of the image). Importers of top-left formats (glTF, MDL) flip v.
//  - Triangles are counter-clockwise seen from the front (SMD and glTF winding).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gb {

// Which world the scene's numbers live in.
enum class UpAxis : uint8_t {
  Z, // Half-Life authoring frame (SMD): Z up, a character faces -Y
  Y, // glTF: Y up, a character faces +Z
};

struct CoordinateSystem {
  UpAxis up = UpAxis::Z;
  double metres_per_unit = 0.0254; // one Half-Life unit is one inch by default
};

// A local transform relative to the parent bone.
struct BonePose {
  glm::vec3 position{0.0f};
  glm::vec3 rotation{0.0f}; // Euler radians, see above
  bool operator==(const BonePose&) const = default;
};

struct Bone {
  std::string name;
  int parent = -1; // index into Scene::bones, always lower than this bone's index; -1 = root
  BonePose rest;   // default pose (studiomdl: from the first reference SMD that has the bone)
  // Set for bones goldbridge made itself (rigid-rebinding helpers), so that exports show them.
  bool helper = false;
  bool operator==(const Bone&) const = default;
};

struct BoneWeight {
  int bone = 0;
  float weight = 1.0f;
  bool operator==(const BoneWeight&) const = default;
};

struct Vertex {
  glm::vec3 position{0.0f}; // model space, in the mesh's bind pose
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f}; // SMD convention: v grows upward
  int bone = 0;       // the one bone the engine binds this vertex to
  // Every skin influence the source gave (Source-style SMD links, glTF joints). Empty when the
  // source was rigid; rigid rebinding (core) chooses `bone` from these.
  std::vector<BoneWeight> weights;
  // Linear RGBA vertex colour (glTF COLOR_0, Assimp colour set 0); meaningful only in a
  // Triangle with `vertex_colored`. GoldSrc has none: core/textures bakes them into textures.
  glm::vec4 color{1.0f};
  bool operator==(const Vertex&) const = default;
};

struct Triangle {
  int material = 0; // index into Scene::materials
  std::array<Vertex, 3> corners;
  bool vertex_colored = false; // the corners' `color` came from the source
  bool operator==(const Triangle&) const = default;
};

// One reference mesh: one reference SMD, or one glTF mesh instance.
struct Mesh {
  std::string name;
  std::vector<Triangle> triangles;
  // The pose the vertices were authored in, one entry per Scene::bones. Reference SMDs of one
  // model may disagree on it; studiomdl makes vertices bone-local with each SMD's own skeleton.
  std::vector<BonePose> bind_pose;
  bool operator==(const Mesh&) const = default;
};

// Texture flags, numbered as the engine numbers them (mdl-v10.md table 11a).
enum MaterialFlags : uint32_t {
  kFlatshade = 0x01,
  kChrome = 0x02,
  kFullbright = 0x04,
  kNoMips = 0x08,
  kAdditive = 0x20,
  kMasked = 0x40,
};

struct Material {
  std::string name; // texture name as the source writes it, e.g. "skin.bmp"
  int image = -1;   // index into Scene::images, -1 when no image was loaded
  uint32_t flags = 0;
  glm::vec4 base_color{1.0f}; // used when there is no image
  bool operator==(const Material&) const = default;
};

enum class PixelFormat : uint8_t {
  Rgba8,    // 4 bytes per pixel
  Indexed8, // 1 byte per pixel into `palette`
};

struct Image {
  std::string name; // file name it came from or will be written to
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::Indexed8;
  std::vector<uint8_t> pixels;        // row-major, first row is the top of the image
  std::array<uint8_t, 768> palette{}; // 256 x RGB, kept exactly as it came (Indexed8)
  int palette_colors = 256;           // colours the source declared (BMP biClrUsed)
  bool operator==(const Image&) const = default;
};

// Animation data as the source holds it: local poses per frame per scene bone.
struct Animation {
  std::string name; // SMD name as the QC writes it, or glTF animation name
  float fps = 30.0f;
  int first_frame = 0; // SMD `time` of frames[0]
  int bone_count = 0;  // == Scene::bones.size() when the animation belongs to a scene
  // bone_present[b]: the source animates bone b. Absent bones take the bone's default pose.
  std::vector<uint8_t> bone_present;
  std::vector<BonePose> poses; // frame-major: poses[frame * bone_count + bone]
  int frame_count() const { return bone_count ? int(poses.size()) / bone_count : 0; }
  const BonePose& pose(int frame, int bone) const {
    return poses[size_t(frame) * bone_count + bone];
  }
  BonePose& pose(int frame, int bone) { return poses[size_t(frame) * bone_count + bone]; }
  bool operator==(const Animation&) const = default;
};

// ---- Half-Life game data (what a QC carries beyond geometry) ----

// Motion and axis bits, as the engine numbers them (mdl-v10.md table 13a).
enum MotionFlags : uint32_t {
  kMotionX = 0x0001,
  kMotionY = 0x0002,
  kMotionZ = 0x0004,
  kMotionXR = 0x0008,
  kMotionYR = 0x0010,
  kMotionZR = 0x0020,
  kMotionLX = 0x0040,
  kMotionLY = 0x0080,
  kMotionLZ = 0x0100,
  kMotionAX = 0x0200,
  kMotionAY = 0x0400,
  kMotionAZ = 0x0800,
  kMotionAXR = 0x1000,
  kMotionAYR = 0x2000,
  kMotionAZR = 0x4000,
  kMotionRLoop = 0x8000, // controllers only
};

struct Event {
  int frame = 0; // absolute SMD frame number, as the QC gives it
  int event = 0;
  std::string options;
  bool operator==(const Event&) const = default;
};

struct Pivot {
  int index = 0;
  int start = 0;
  int end = 0;
  bool operator==(const Pivot&) const = default;
};

struct BlendAxis {
  uint32_t type = 0; // one motion bit, 0 = none
  float start = 0.0f;
  float end = 1.0f;
  bool operator==(const BlendAxis&) const = default;
};

struct Sequence {
  std::string name;
  std::vector<int> blends; // indices into Scene::animations, one per blend (>= 1)
  float fps = 30.0f;
  bool loop = false;
  uint32_t motion = 0; // MotionFlags
  // Travel the LX/LY/LZ extraction removed over the whole sequence (mstudioseqdesc_t
  // linearmovement), engine axes (X forward = SMD -Y, Y left = SMD +X, Z up), model units.
  glm::vec3 linear_movement{0.0f};
  std::string activity_name; // e.g. "ACT_IDLE"; empty = none
  int activity = 0;          // ACT_ number (0 = none)
  int activity_weight = 0;
  std::vector<Event> events;
  std::vector<Pivot> pivots;
  std::array<BlendAxis, 2> blend_axes{};
  int frame_start = 0; // `frame start end`: SMD times outside are not read
  int frame_end = 2047;
  // Effective per-sequence settings (the QC's $origin/$scale defaults already resolved).
  glm::vec3 origin{0.0f};
  float rotate_degrees = 0.0f; // added to the built-in 90 degree root turn
  float scale = 1.0f;
  int entry_node = 0; // 1-based, 0 = none
  int exit_node = 0;
  bool reversible = false; // rtransition
  int group = 0;           // index into GameData::sequence_groups
  bool operator==(const Sequence&) const = default;
};

struct BodyModel {
  std::string name;     // SMD name as the QC writes it, or "blank"
  int mesh = -1;        // index into Scene::meshes; -1 = blank
  bool reverse = false; // `reverse`: keep the source winding (no flip)
  float scale = 1.0f;   // effective scale of this model
  bool operator==(const BodyModel&) const = default;
};

struct BodyPart {
  std::string name;
  std::vector<BodyModel> models;
  bool operator==(const BodyPart&) const = default;
};

struct TextureGroup {
  std::string name;
  // families[f][k]: material used in family f for slot k; families[0] lists the replaced slots.
  std::vector<std::vector<int>> families;
  bool operator==(const TextureGroup&) const = default;
};

struct Controller {
  int channel = 0;   // 0..3 entity controllers, 4 = mouth
  std::string bone;  // matched case-insensitively against Scene::bones
  uint32_t type = 0; // one motion bit
  float start = 0.0f;
  float end = 0.0f;
  bool operator==(const Controller&) const = default;
};

struct Attachment {
  std::string name;
  std::string bone;
  glm::vec3 origin{0.0f}; // bone-local
  bool operator==(const Attachment&) const = default;
};

struct Hitbox {
  int group = 0;
  std::string bone;
  glm::vec3 min{0.0f}; // bone-local
  glm::vec3 max{0.0f};
  bool operator==(const Hitbox&) const = default;
};

struct HitGroup {
  int group = 0;
  std::string bone;
  bool operator==(const HitGroup&) const = default;
};

struct SequenceGroup {
  std::string label; // "default" for group 0
  bool operator==(const SequenceGroup&) const = default;
};

struct BoneRename {
  std::string from;
  std::string to;
  bool operator==(const BoneRename&) const = default;
};

struct GameData {
  std::string model_name; // $modelname
  std::vector<Sequence> sequences;
  std::vector<SequenceGroup> sequence_groups{SequenceGroup{"default"}};
  int sequence_group_size_kib = 0; // $sequencegroupsize, 0 = unset
  std::vector<BodyPart> body_parts;
  std::vector<TextureGroup> texture_groups;
  std::vector<Controller> controllers;
  std::vector<Attachment> attachments;
  std::vector<Hitbox> hitboxes;
  std::vector<HitGroup> hit_groups;
  glm::vec3 eye_position{0.0f};             // as the QC gives it (SMD axes; the compiler turns it)
  glm::vec3 bbox_min{0.0f}, bbox_max{0.0f}; // movement hull ($bbox), engine axes
  glm::vec3 cbox_min{0.0f}, cbox_max{0.0f}; // clipping box ($cbox), engine axes
  int flags = 0;
  float gamma = 1.8f;
  bool external_textures = false;
  bool clip_to_textures = false;
  std::vector<std::string> mirror_bones;
  std::vector<BoneRename> renamed_bones;
  std::string root_bone;                              // $root: parsed, unused by the engine
  std::vector<std::pair<int, std::string>> qc_pivots; // $pivot: parsed, unused
  bool operator==(const GameData&) const = default;
};

struct Scene {
  CoordinateSystem coordinates;
  std::vector<Bone> bones;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<Animation> animations;
  GameData game;
  // "file:line: text" notes for things that were read but changed or dropped.
  std::vector<std::string> warnings;
  bool operator==(const Scene& other) const {
    return coordinates.up == other.coordinates.up &&
           coordinates.metres_per_unit == other.coordinates.metres_per_unit &&
           bones == other.bones && meshes == other.meshes && materials == other.materials &&
           images == other.images && animations == other.animations && game == other.game;
  }
};

// Index of the bone called `name` (exact match), -1 when absent.
int find_bone(const Scene& scene, const std::string& name);
// Same, ignoring ASCII case (how studiomdl matches controllers, attachments and hitboxes).
int find_bone_ignore_case(const Scene& scene, const std::string& name);
// Index of the material called `name` (ASCII case ignored, as studiomdl compares textures).
int find_material(const Scene& scene, const std::string& name);

} // namespace gb
