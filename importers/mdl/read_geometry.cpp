// Body parts, models (submodels), vertices, normals, meshes and their strip/fan command
// streams (mdl-v10.md §12).
#include "importers/mdl/mdl_parts.h"

#include <cstdlib>

namespace gb::mdl_read {

namespace {

#define GB_MODEL_FIELD(name)                                                                       \
  Field {                                                                                          \
    label + " " #name, at + int64_t(offsetof(mdl::Model, name))                                    \
  }

std::vector<glm::vec3> read_points(const Bytes& file, int64_t offset, int64_t count,
                                   const Field& field) {
  std::vector<glm::vec3> points;
  points.reserve(size_t(count));
  for (const mdl::Vec3& v : file.read_array<mdl::Vec3>(offset, count, field)) {
    const int64_t at = offset + int64_t(points.size() * sizeof(mdl::Vec3));
    check_finite(file, at, v, field.name + " entry " + std::to_string(points.size()));
    points.emplace_back(v.x, v.y, v.z);
  }
  return points;
}

std::vector<uint8_t> read_bone_bytes(const Bytes& file, int64_t offset, int64_t count,
                                     const Field& field, size_t bones) {
  std::vector<uint8_t> values = file.read_array<uint8_t>(offset, count, field);
  for (size_t i = 0; i < values.size(); ++i)
    if (values[i] >= bones)
      file.fail(offset + int64_t(i), field.name + " entry " + std::to_string(i) + ": bone " +
                                         std::to_string(values[i]) + " does not exist (" +
                                         std::to_string(bones) + " bones)");
  return values;
}

// The command stream: i16 count (0 ends, > 0 strip, < 0 fan), then |count| corner records.
std::vector<compiled::TriangleCommand> read_commands(const Bytes& file, int64_t offset,
                                                     const Field& field,
                                                     const compiled::SubModel& model) {
  std::vector<compiled::TriangleCommand> commands;
  int64_t at = offset;
  for (;;) {
    const auto count = file.read<int16_t>(at, field);
    if (count == 0) break;
    compiled::TriangleCommand command;
    command.fan = count < 0;
    const int64_t corners = std::abs(int64_t(count));
    for (const mdl::TriVertex& v : file.read_array<mdl::TriVertex>(at + 2, corners, field)) {
      if (v.vertindex < 0 || size_t(v.vertindex) >= model.vertices.size() || v.normindex < 0 ||
          size_t(v.normindex) >= model.normals.size())
        file.fail(at + 2 + 8 * int64_t(command.corners.size()),
                  field.name + ": corner vertex " + std::to_string(v.vertindex) + " normal " +
                      std::to_string(v.normindex) + " out of range (" +
                      std::to_string(model.vertices.size()) + " vertices, " +
                      std::to_string(model.normals.size()) + " normals)");
      command.corners.push_back(
          compiled::TriangleCommand::Corner{v.vertindex, v.normindex, v.s, v.t});
    }
    commands.push_back(std::move(command));
    at += 2 + 8 * corners;
  }
  return commands;
}

// skin_slots: columns of the skin table, -1 when no table was read (nothing to check against).
void read_meshes(const Bytes& file, const mdl::Model& m, const std::string& label, int64_t at,
                 int skin_slots, compiled::SubModel& model) {
  const int64_t n = file.count(m.nummesh, GB_MODEL_FIELD(nummesh), sizeof(mdl::Mesh));
  const auto raw = file.read_array<mdl::Mesh>(m.meshindex, n, GB_MODEL_FIELD(meshindex));
  for (size_t i = 0; i < raw.size(); ++i) {
    const int64_t mesh_at = m.meshindex + int64_t(i * sizeof(mdl::Mesh));
    const Field tri_field{label + " mesh " + std::to_string(i) + " triindex",
                          mesh_at + int64_t(offsetof(mdl::Mesh, triindex))};
    if (skin_slots >= 0 && (raw[i].skinref < 0 || raw[i].skinref >= skin_slots))
      file.fail(mesh_at + int64_t(offsetof(mdl::Mesh, skinref)),
                label + " mesh " + std::to_string(i) + ": skinref " +
                    std::to_string(raw[i].skinref) + " is not a slot of the skin table (" +
                    std::to_string(skin_slots) + " slots)");
    compiled::Mesh mesh;
    mesh.skin_ref = raw[i].skinref;
    mesh.triangle_count = raw[i].numtris;
    mesh.normal_count = raw[i].numnorms;
    mesh.commands = read_commands(file, raw[i].triindex, tri_field, model);
    model.meshes.push_back(std::move(mesh));
  }
}

compiled::SubModel read_model(const Bytes& file, int64_t at, const std::string& owner, size_t bones,
                              int skin_slots) {
  const auto m = file.read<mdl::Model>(at, Field{owner + " modelindex", at});
  compiled::SubModel model;
  model.name = fixed_name(m.name);
  const std::string label = owner + " model '" + model.name + "'";
  const int64_t nv = file.count(m.numverts, GB_MODEL_FIELD(numverts), sizeof(mdl::Vec3));
  model.vertex_bones =
      read_bone_bytes(file, m.vertinfoindex, nv, GB_MODEL_FIELD(vertinfoindex), bones);
  model.vertices = read_points(file, m.vertindex, nv, GB_MODEL_FIELD(vertindex));
  const int64_t nn = file.count(m.numnorms, GB_MODEL_FIELD(numnorms), sizeof(mdl::Vec3));
  model.normal_bones =
      read_bone_bytes(file, m.norminfoindex, nn, GB_MODEL_FIELD(norminfoindex), bones);
  model.normals = read_points(file, m.normindex, nn, GB_MODEL_FIELD(normindex));
  read_meshes(file, m, label, at, skin_slots, model);
  return model;
}

} // namespace

void read_geometry(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int skin_slots = model.skin_families.empty() ? -1 : model.skin_ref_count;
  const int64_t n =
      file.count(h.numbodyparts, GB_HEADER_FIELD(numbodyparts), sizeof(mdl::BodyPart));
  const auto parts =
      file.read_array<mdl::BodyPart>(h.bodypartindex, n, GB_HEADER_FIELD(bodypartindex));
  for (size_t p = 0; p < parts.size(); ++p) {
    const int64_t at = h.bodypartindex + int64_t(p * sizeof(mdl::BodyPart));
    compiled::BodyPart part;
    part.name = fixed_name(parts[p].name);
    part.base = parts[p].base;
    const std::string label = "body part " + std::to_string(p) + " '" + part.name + "'";
    const Field count_field{label + " nummodels", at + int64_t(offsetof(mdl::BodyPart, nummodels))};
    const Field index_field{label + " modelindex",
                            at + int64_t(offsetof(mdl::BodyPart, modelindex))};
    const int64_t models = file.count(parts[p].nummodels, count_field, sizeof(mdl::Model));
    file.check_range(parts[p].modelindex, models, sizeof(mdl::Model), index_field);
    for (int64_t m = 0; m < models; ++m)
      part.models.push_back(read_model(file, parts[p].modelindex + m * int64_t(sizeof(mdl::Model)),
                                       label, model.bones.size(), skin_slots));
    model.body_parts.push_back(std::move(part));
  }
}

} // namespace gb::mdl_read
