// mdl_to_scene: bones, geometry, materials and images. Vertices are posed with the bone
// defaults (the pose studiomdl made them bone-local with), so they come out in the SMD frame.
#include "importers/mdl/mdl_to_scene.h"

#include "core/error.h"
#include "formats/mdl/pose.h"
#include "formats/mdl/triangle_commands.h"
#include "importers/mdl/mdl_to_scene_parts.h"

#include <utility>

namespace gb {

namespace mdl_scene {

namespace {

void add_bones(const compiled::Model& model, Scene& scene) {
  for (const compiled::Bone& b : model.bones) {
    Bone bone;
    bone.name = b.name;
    bone.parent = b.parent;
    bone.rest.position = glm::vec3(b.value[0], b.value[1], b.value[2]);
    bone.rest.rotation = glm::vec3(b.value[3], b.value[4], b.value[5]);
    // The MDL has no field saying a bone is one of goldbridge's rigid-rebinding helpers
    // (core/rigging/helper_bones.cpp); their name, helper_<joint>_<joint>_<percent>, marks
    // them, so that a glTF export of a converted model flags them again.
    bone.helper = b.name.rfind("helper_", 0) == 0;
    scene.bones.push_back(std::move(bone));
  }
}

void add_materials(const compiled::Model& model, Scene& scene) {
  for (const compiled::Texture& t : model.textures) {
    Image image;
    image.name = t.name;
    image.width = t.width;
    image.height = t.height;
    image.format = PixelFormat::Indexed8;
    image.pixels = t.pixels;
    image.palette = t.palette;
    Material material;
    material.name = t.name;
    material.image = int(scene.images.size());
    material.flags = uint32_t(t.flags);
    scene.images.push_back(std::move(image));
    scene.materials.push_back(std::move(material));
  }
}

// Material of a mesh's skin slot in family 0; slots without a texture (missing T.mdl) get a
// placeholder material named after the slot.
int material_of(const compiled::Model& model, int skin_ref, Scene& scene) {
  if (!model.skin_families.empty() && skin_ref >= 0 &&
      size_t(skin_ref) < model.skin_families[0].size()) {
    const int texture = model.skin_families[0][size_t(skin_ref)];
    if (texture >= 0 && size_t(texture) < model.textures.size()) return texture;
  }
  const std::string name = "skinref" + std::to_string(skin_ref);
  for (size_t i = model.textures.size(); i < scene.materials.size(); ++i)
    if (scene.materials[i].name == name) return int(i);
  scene.warnings.push_back(model.name + ": no texture for skin slot " + std::to_string(skin_ref) +
                           ", material '" + name + "' has no image");
  scene.materials.push_back(Material{name, -1, 0, glm::vec4(1.0f)});
  return int(scene.materials.size() - 1);
}

Vertex corner_vertex(const compiled::SubModel& sub, const compiled::TriangleCommand::Corner& c,
                     const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                     const Image* image) {
  if (c.vertex < 0 || size_t(c.vertex) >= positions.size() || c.normal < 0 ||
      size_t(c.normal) >= normals.size())
    fail_in_file("submodel '" + sub.name + "'", "triangle corner vertex " +
                                                    std::to_string(c.vertex) + " normal " +
                                                    std::to_string(c.normal) + " out of range");
  Vertex v;
  v.position = positions[size_t(c.vertex)];
  v.normal = normals[size_t(c.normal)];
  v.bone = sub.vertex_bones[size_t(c.vertex)];
  if (image && image->width > 0 && image->height > 0) // texels from the top-left; SMD v is up
    v.uv = glm::vec2(float(c.s) / float(image->width), 1.0f - float(c.t) / float(image->height));
  return v;
}

Mesh submodel_mesh(const compiled::Model& model, const compiled::SubModel& sub,
                   const std::vector<glm::mat4>& bind, Scene& scene) {
  Mesh mesh;
  mesh.name = sub.name;
  for (const Bone& bone : scene.bones) mesh.bind_pose.push_back(bone.rest);
  const std::vector<glm::vec3> positions = mdl::posed_vertices(sub, bind);
  const std::vector<glm::vec3> normals = mdl::posed_normals(sub, bind);
  size_t triangles =
      0; // reserved: a Triangle is ~200 bytes, and the list otherwise grows by copies
  for (const compiled::Mesh& m : sub.meshes) triangles += mdl::triangle_count(m);
  mesh.triangles.reserve(triangles);
  for (const compiled::Mesh& m : sub.meshes) {
    const int material = material_of(model, m.skin_ref, scene);
    const int image_index = scene.materials[size_t(material)].image;
    const Image* image = image_index >= 0 ? &scene.images[size_t(image_index)] : nullptr;
    for (const mdl::CommandTriangle& t : mdl::mesh_triangles(m)) {
      Triangle tri;
      tri.material = material;
      // The file's triangles are clockwise (coordinates.md §6): reverse to counter-clockwise.
      tri.corners = {corner_vertex(sub, t[0], positions, normals, image),
                     corner_vertex(sub, t[2], positions, normals, image),
                     corner_vertex(sub, t[1], positions, normals, image)};
      mesh.triangles.push_back(tri);
    }
  }
  return mesh;
}

void add_meshes(const compiled::Model& model, Scene& scene) {
  const std::vector<glm::mat4> bind = mdl::bone_matrices(model, mdl::default_pose(model));
  for (const compiled::BodyPart& part : model.body_parts) {
    BodyPart body{part.name, {}};
    for (const compiled::SubModel& sub : part.models) {
      BodyModel entry{sub.name, -1, false, 1.0f};
      if (!sub.meshes.empty() || !sub.vertices.empty()) {
        entry.mesh = int(scene.meshes.size());
        scene.meshes.push_back(submodel_mesh(model, sub, bind, scene));
      }
      body.models.push_back(entry);
    }
    scene.game.body_parts.push_back(std::move(body));
  }
}

// One texture group listing the slots some family replaces (TextureGroup convention:
// families[0] = the replaced slots' family-0 materials).
void add_texture_groups(const compiled::Model& model, Scene& scene) {
  if (model.skin_families.size() < 2) return;
  std::vector<size_t> slots;
  for (size_t s = 0; s < model.skin_families[0].size(); ++s)
    for (const auto& family : model.skin_families)
      if (s < family.size() && family[s] != model.skin_families[0][s]) {
        slots.push_back(s);
        break;
      }
  TextureGroup group{"skins", {}};
  for (const auto& family : model.skin_families) {
    std::vector<int> row;
    for (size_t s : slots) row.push_back(s < family.size() ? family[s] : model.skin_families[0][s]);
    group.families.push_back(std::move(row));
  }
  scene.game.texture_groups.push_back(std::move(group));
}

} // namespace

void add_geometry(const compiled::Model& model, Scene& scene) {
  add_bones(model, scene);
  add_materials(model, scene);
  add_meshes(model, scene);
  add_texture_groups(model, scene);
}

} // namespace mdl_scene

Scene mdl_to_scene(const compiled::Model& model, const std::string& file_name) {
  Scene scene;
  // The steps name the model by its header name (`headcrab.mdl` inside `hc_amp.mdl`); the
  // user knows the file they gave, so messages name that.
  try {
    mdl_scene::add_geometry(model, scene);
    mdl_scene::add_game_data(model, scene);
  } catch (const Error& e) {
    if (file_name.empty() || e.where().file != model.name) throw;
    SourcePosition where = e.where();
    where.file = file_name;
    throw Error(where, e.detail());
  }
  if (!file_name.empty())
    for (std::string& warning : scene.warnings)
      if (warning.starts_with(model.name + ": "))
        warning = file_name + warning.substr(model.name.size());
  return scene;
}

Scene mdl_to_scene(compiled::Model&& model, const std::string& file_name) {
  std::vector<std::vector<uint8_t>> pixels;
  for (compiled::Texture& t : model.textures) pixels.push_back(std::move(t.pixels));
  Scene scene = mdl_to_scene(std::as_const(model), file_name);
  // add_materials made image i of texture i, the only images there are.
  for (size_t i = 0; i < pixels.size(); ++i) scene.images[i].pixels = std::move(pixels[i]);
  return scene;
}

} // namespace gb
