// Reference mesh processing (studiomdl-behaviour.md §7): bone-local vertices and normals,
// flipped winding, normal and vertex merging, one mesh per texture, strips per mesh.
//
// Vertex merge decision: Valve truncates bone-local positions to 0.01 and merges within 0.001,
// which moves every vertex by up to 0.01 units. We keep full float precision and merge a vertex
// into the first earlier one with the same bone and every coordinate within
// kVertexMergeDistance (0.001, core/submodel_counts.h, the rule core fits body parts by), so a
// stored vertex is at most 0.001 units from any source corner it stands for - far inside the 0.05
// pose tolerance - and identical source corners always merge. A spatial hash keeps this linear in
// the corner count.
#include "core/error.h"
#include "core/math.h"
#include "core/submodel_counts.h"
#include "exporters/mdl/geometry_steps.h"
#include "formats/mdl/mdl_layout.h"

namespace gb::compile {
namespace {

struct MeshBuild {
  int texture = 0;
  NormalPool normals;
  std::vector<StoredTriangle> triangles;
};

// Bone frames of the pose the mesh was authored in (its own SMD skeleton).
BoneFrames bind_frames(const Scene& scene, const Mesh& mesh, const std::string& where) {
  if (mesh.bind_pose.size() == scene.bones.size())
    return bone_frames(world_matrices(scene.bones, mesh.bind_pose));
  if (mesh.bind_pose.empty()) return bone_frames(rest_world_matrices(scene.bones));
  fail_in_file(where, "mesh '" + mesh.name + "' has a bind pose of " +
                          std::to_string(mesh.bind_pose.size()) + " bones but the scene has " +
                          std::to_string(scene.bones.size()));
}

void fail_limit(const std::string& where, const std::string& smd, const std::string& what,
                size_t count, int limit, const std::string& advice) {
  fail_in_file(where, "model '" + smd + "' has " + std::to_string(count) + " " + what +
                          ", the engine limit is " + std::to_string(limit) + "; " + advice);
}

class SubModelBuilder {
public:
  SubModelBuilder(const Scene& scene, const BodyModel& bm, const BoneTable& bones,
                  const TextureTable& textures, const compiled::Model& model,
                  const CompileOptions& options)
      : scene_(scene), bm_(bm), bones_(bones), textures_(textures), model_(model),
        where_(options.source_name), limits_(options.limits),
        normal_merge_degrees_(options.normal_merge_degrees) {}

  compiled::SubModel build() {
    out_.name = bm_.name;
    const Mesh& mesh = scene_.meshes[size_t(bm_.mesh)];
    if (mesh.triangles.size() > size_t(limits_.triangles))
      fail_limit(where_, bm_.name, "triangles", mesh.triangles.size(), limits_.triangles,
                 "split it into several $body parts");
    frames_ = bind_frames(scene_, mesh, where_);
    for (const Triangle& tri : mesh.triangles) add_triangle(tri);
    check_counts();
    out_.vertices = vertices_.positions();
    out_.vertex_bones.assign(vertices_.bones().begin(), vertices_.bones().end());
    finish_meshes();
    return std::move(out_);
  }

private:
  MeshBuild& mesh_for(int material) {
    const int tex = (material >= 0 && size_t(material) < textures_.material_to_texture.size())
                        ? textures_.material_to_texture[size_t(material)]
                        : -1;
    if (tex < 0)
      fail_in_file(where_, "model '" + bm_.name + "' uses material " + std::to_string(material) +
                               " that has no texture");
    for (MeshBuild& m : meshes_)
      if (m.texture == tex) return m;
    meshes_.push_back({tex, NormalPool(normal_merge_degrees_), {}});
    return meshes_.back();
  }

  uint8_t compiled_bone(int scene_bone) const {
    const int b = (scene_bone >= 0 && size_t(scene_bone) < bones_.scene_to_compiled.size())
                      ? bones_.scene_to_compiled[size_t(scene_bone)]
                      : -1;
    if (b < 0)
      fail_in_file(where_, "model '" + bm_.name + "' has a vertex on bone " +
                               std::to_string(scene_bone) + " which is not in the bone table");
    return uint8_t(b);
  }

  void add_triangle(const Triangle& tri) {
    MeshBuild& mesh = mesh_for(tri.material);
    const auto texels =
        texel_coordinates(tri, model_.textures[size_t(mesh.texture)], where_ + ": " + bm_.name);
    StoredTriangle stored{};
    for (int i = 0; i < 3; ++i) {
      const Vertex& v = tri.corners[size_t(i)];
      if (v.bone < 0 || size_t(v.bone) >= frames_.origin.size())
        fail_in_file(where_, "model '" + bm_.name + "' has a vertex on unknown bone " +
                                 std::to_string(v.bone));
      const uint8_t bone = compiled_bone(v.bone);
      const glm::mat3& inv = frames_.inverse_rotation[size_t(v.bone)];
      const glm::vec3 local = bm_.scale * (inv * (v.position - frames_.origin[size_t(v.bone)]));
      const glm::vec3 normal = unit_normal(inv * v.normal);
      // MDL triangles are clockwise: reverse the corners unless the body says `reverse`.
      const int slot = bm_.reverse ? i : 2 - i;
      stored[size_t(slot)] = {int16_t(vertices_.add(bone, local)),
                              int16_t(mesh.normals.add(bone, normal)), texels[size_t(i)][0],
                              texels[size_t(i)][1]};
    }
    mesh.triangles.push_back(stored);
  }

  // Counted as core counts them when it fits body parts (core/submodel_counts.h).
  void check_counts() const {
    if (vertices_.size() > size_t(limits_.vertices))
      fail_limit(where_, bm_.name, "unique vertices", vertices_.size(), limits_.vertices,
                 "split it into several $body parts or simplify it");
    size_t normals = 0;
    for (const MeshBuild& m : meshes_) normals += m.normals.size();
    if (normals > size_t(limits_.normals))
      fail_limit(where_, bm_.name, "unique normals", normals, limits_.normals,
                 "split it, smooth it, or raise the normal-merge angle (-a)");
    if (meshes_.size() > size_t(limits_.meshes))
      fail_limit(where_, bm_.name, "meshes (textures)", meshes_.size(), limits_.meshes,
                 "use fewer textures");
  }

  // Normals are renumbered so each mesh's run is contiguous, meshes in order (§15).
  void finish_meshes() {
    for (MeshBuild& m : meshes_) {
      const int16_t base = int16_t(out_.normals.size());
      out_.normals.insert(out_.normals.end(), m.normals.normals().begin(),
                          m.normals.normals().end());
      out_.normal_bones.insert(out_.normal_bones.end(), m.normals.bones().begin(),
                               m.normals.bones().end());
      for (StoredTriangle& tri : m.triangles)
        for (Corner& c : tri) c.normal = int16_t(c.normal + base);
      compiled::Mesh mesh;
      mesh.skin_ref = m.texture;
      mesh.triangle_count = int(m.triangles.size());
      mesh.normal_count = int(m.normals.size());
      mesh.commands = build_strips(m.triangles);
      out_.meshes.push_back(std::move(mesh));
    }
  }

  const Scene& scene_;
  const BodyModel& bm_;
  const BoneTable& bones_;
  const TextureTable& textures_;
  const compiled::Model& model_;
  std::string where_;
  const EngineLimits& limits_;
  float normal_merge_degrees_;
  compiled::SubModel out_;
  VertexPool vertices_;
  BoneFrames frames_;
  std::vector<MeshBuild> meshes_;
};

void check_body_limits(const Scene& scene, const CompileOptions& options) {
  const auto& parts = scene.game.body_parts;
  if (parts.size() > size_t(options.limits.body_parts))
    fail_in_file(options.source_name, "the model has " + std::to_string(parts.size()) +
                                          " body parts, the limit is " +
                                          std::to_string(options.limits.body_parts));
  size_t models = 0;
  for (const BodyPart& part : parts) models += part.models.size();
  if (models > size_t(options.limits.models))
    fail_in_file(options.source_name, "the model has " + std::to_string(models) +
                                          " body models in total, the limit is " +
                                          std::to_string(options.limits.models) +
                                          "; use fewer $bodygroup entries");
  for (const BodyPart& part : parts)
    for (const BodyModel& bm : part.models)
      if (bm.mesh >= int(scene.meshes.size()))
        fail_in_file(options.source_name, "body model '" + bm.name + "' names mesh " +
                                              std::to_string(bm.mesh) + " which does not exist");
}

} // namespace

std::string fit_path_name(const std::string& name, size_t limit, const std::string& what,
                          const std::string& where, std::vector<std::string>* messages) {
  if (name.size() <= limit) return name;
  std::string shorter = name;
  while (shorter.size() > limit) {
    const size_t slash = shorter.find_first_of("/\\");
    if (slash == std::string::npos)
      fail_in_file(where, what + " '" + name + "' is " + std::to_string(name.size()) +
                              " bytes long, the limit is " + std::to_string(limit) +
                              "; shorten it");
    shorter.erase(0, slash + 1);
  }
  if (messages)
    messages->push_back(where + ": " + what + " '" + name + "' is longer than " +
                        std::to_string(limit) + " bytes; stored as '" + shorter + "'");
  return shorter;
}

compiled::SubModel compile_submodel(const Scene& scene, const BodyModel& body_model,
                                    const BoneTable& bones, const TextureTable& textures,
                                    const compiled::Model& model, const CompileOptions& options) {
  if (body_model.mesh < 0) {
    compiled::SubModel blank;
    blank.name = "blank";
    return blank;
  }
  return SubModelBuilder(scene, body_model, bones, textures, model, options).build();
}

void compile_geometry(const Scene& scene, const BoneTable& bones, const CompileOptions& options,
                      compiled::Model& model, std::vector<std::string>* messages) {
  check_body_limits(scene, options);
  const TextureTable textures = compile_textures(scene, options, model, messages);
  model.body_parts.clear();
  int base = 1;
  for (const BodyPart& part : scene.game.body_parts) {
    compiled::BodyPart out;
    out.name = part.name;
    out.base = base;
    for (const BodyModel& bm : part.models) {
      out.models.push_back(compile_submodel(scene, bm, bones, textures, model, options));
      out.models.back().name = fit_path_name(out.models.back().name, mdl::kLongName - 1,
                                             "model name", options.source_name, messages);
    }
    base *= std::max<int>(1, int(part.models.size()));
    model.body_parts.push_back(std::move(out));
  }
}

} // namespace gb::compile
