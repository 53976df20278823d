#include "exporters/render/posing.h"

#include "core/error.h"
#include "formats/mdl/pose.h"
#include "formats/mdl/triangle_commands.h"

#include <algorithm>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

namespace gb::render {

std::vector<const compiled::SubModel*> chosen_submodels(const compiled::Model& model, int body) {
  std::vector<const compiled::SubModel*> chosen;
  for (const compiled::BodyPart& part : model.body_parts) {
    if (part.models.empty()) continue;
    const int base = part.base > 0 ? part.base : 1;
    chosen.push_back(&part.models[size_t((body / base) % int(part.models.size()))]);
  }
  return chosen;
}

std::vector<std::vector<BonePose>> pose_frames(const compiled::Model& model, const PoseChoice& pose,
                                               bool every_frame) {
  if (shows_bind_pose(model, pose)) return {mdl::default_pose(model)};
  if (!every_frame) return {mdl::sequence_pose(model, pose.sequence, 0, pose.frame)};
  const std::vector<BonePose> all = mdl::sequence_frames(model, pose.sequence, 0);
  const size_t bones = model.bones.size();
  std::vector<std::vector<BonePose>> frames;
  for (size_t at = 0; bones > 0 && at + bones <= all.size(); at += bones)
    frames.emplace_back(all.begin() + long(at), all.begin() + long(at + bones));
  if (frames.empty()) frames.push_back(mdl::default_pose(model));
  return frames;
}

std::vector<glm::mat4> posed_bones(const compiled::Model& model, const std::vector<BonePose>& local,
                                   bool bind) {
  std::vector<glm::mat4> bones = mdl::bone_matrices(model, local);
  if (!bind) return bones;
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1));
  for (glm::mat4& bone : bones) bone = turn * bone;
  return bones;
}

namespace {

int texture_of(const compiled::Model& model, int skin, int skin_ref) {
  int texture = skin_ref;
  if (!model.skin_families.empty()) {
    const auto& family = model.skin_families[size_t(skin)];
    texture = skin_ref >= 0 && size_t(skin_ref) < family.size() ? family[size_t(skin_ref)] : -1;
  }
  return texture >= 0 && size_t(texture) < model.textures.size() ? texture : -1;
}

void add_submodel(const compiled::Model& model, const compiled::SubModel& sub,
                  const std::vector<glm::mat4>& bones, int skin, std::vector<PosedTriangle>& out) {
  const std::vector<glm::vec3> positions = mdl::posed_vertices(sub, bones);
  const std::vector<glm::vec3> normals = mdl::posed_normals(sub, bones);
  for (const compiled::Mesh& mesh : sub.meshes) {
    const int texture = texture_of(model, skin, mesh.skin_ref);
    for (const mdl::CommandTriangle& t : mdl::mesh_triangles(mesh)) {
      PosedTriangle tri;
      tri.texture = texture;
      // The file's triangles are clockwise seen from the front (coordinates.md §6).
      const mdl::Corner* corners[3] = {&t[0], &t[2], &t[1]};
      for (int k = 0; k < 3; ++k) {
        const mdl::Corner& c = *corners[k];
        if (c.vertex < 0 || size_t(c.vertex) >= positions.size() || c.normal < 0 ||
            size_t(c.normal) >= normals.size())
          fail_in_file("model '" + model.name + "'",
                       "submodel '" + sub.name + "': a triangle corner is out of range");
        tri.positions[size_t(k)] = positions[size_t(c.vertex)];
        tri.normals[size_t(k)] = normals[size_t(c.normal)];
        tri.texels[size_t(k)] = glm::vec2(float(c.s), float(c.t));
      }
      out.push_back(tri);
    }
  }
}

std::string range_text(int value, size_t count) {
  return std::to_string(value) + " is out of range (0.." + std::to_string(int(count) - 1) + ")";
}

} // namespace

void check_pose(const compiled::Model& model, const PoseChoice& pose, const std::string& source) {
  if (!pose.bind && !model.sequences.empty()) {
    if (pose.sequence < 0 || size_t(pose.sequence) >= model.sequences.size())
      fail_in_file(source, "sequence " + range_text(pose.sequence, model.sequences.size()));
    const compiled::Sequence& seq = model.sequences[size_t(pose.sequence)];
    if (pose.frame < 0 || pose.frame >= seq.frame_count)
      fail_in_file(source, "frame " + range_text(pose.frame, size_t(seq.frame_count)) +
                               " of sequence '" + seq.name + "'");
  }
  const size_t families = model.skin_families.empty() ? 1 : model.skin_families.size();
  if (pose.skin < 0 || size_t(pose.skin) >= families)
    fail_in_file(source, "skin " + range_text(pose.skin, families));
  size_t bodies = 1; // saturated: a damaged file's counts must not wrap the product around
  for (const compiled::BodyPart& part : model.body_parts) {
    const size_t count = std::max<size_t>(1, part.models.size()), limit = size_t(1) << 30;
    bodies = count > limit / bodies ? limit : bodies * count;
  }
  if (pose.body < 0 || size_t(pose.body) >= bodies)
    fail_in_file(source, "body " + range_text(pose.body, bodies));
}

std::vector<PosedTriangle> posed_triangles(const compiled::Model& model, const PoseChoice& pose) {
  const std::vector<glm::mat4> bones =
      posed_bones(model, pose_frames(model, pose, false).front(), shows_bind_pose(model, pose));
  std::vector<PosedTriangle> triangles;
  for (const compiled::SubModel* sub : chosen_submodels(model, pose.body))
    add_submodel(model, *sub, bones, pose.skin, triangles);
  return triangles;
}

} // namespace gb::render
