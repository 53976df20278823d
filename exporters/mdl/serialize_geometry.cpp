// Body parts, models, meshes, triangle commands and textures in the order Valve's compiler
// writes them (mdl-v10.md §12, §14 steps 6-8), every block followed by 4-byte alignment.
#include "core/error.h"
#include "exporters/mdl/serialize_writer.h"

#include <cstdint>

namespace gb::serialize {
namespace {

// Triangle commands index vertices and normals with i16.
int32_t index_count(size_t n, const std::string& what, const std::string& file) {
  if (n > size_t(INT16_MAX))
    fail_in_file(file, what + " has " + std::to_string(n) + " entries, more than 16 bits index");
  return int32_t(n);
}

void write_commands(ByteWriter& out, const compiled::Mesh& mesh, const std::string& file) {
  for (const compiled::TriangleCommand& cmd : mesh.commands) {
    const size_t n = cmd.corners.size();
    if (n < 3 || n > size_t(mdl::kMaxStripLength))
      fail_in_file(file, "a triangle command has " + std::to_string(n) + " corners (3.." +
                             std::to_string(mdl::kMaxStripLength) + ")");
    out.append(int16_t(cmd.fan ? -int(n) : int(n)));
    for (const auto& c : cmd.corners) {
      auto record = zeroed<mdl::TriVertex>();
      record.vertindex = c.vertex;
      record.normindex = c.normal;
      record.s = c.s;
      record.t = c.t;
      out.append(record);
    }
  }
  out.append(int16_t(0));
  out.align4();
}

// One model's arrays; returns its descriptor with every offset filled.
mdl::Model write_model(ByteWriter& out, const compiled::SubModel& sub, const std::string& file) {
  auto m = zeroed<mdl::Model>();
  copy_name(m.name, sizeof m.name, sub.name, "model name", file);
  if (sub.vertex_bones.size() != sub.vertices.size() ||
      sub.normal_bones.size() != sub.normals.size())
    fail_in_file(file, "model '" + sub.name + "': bone bytes and positions disagree");
  m.numverts = index_count(sub.vertices.size(), "model " + sub.name, file);
  m.numnorms = index_count(sub.normals.size(), "model " + sub.name, file);
  m.nummesh = int32_t(sub.meshes.size());
  m.vertinfoindex = out.offset();
  out.append_bytes(sub.vertex_bones.data(), sub.vertex_bones.size());
  out.align4();
  m.norminfoindex = out.offset();
  out.append_bytes(sub.normal_bones.data(), sub.normal_bones.size());
  out.align4();
  m.vertindex = out.offset();
  for (const glm::vec3& v : sub.vertices) out.append(vec3(v));
  m.normindex = out.offset();
  for (const glm::vec3& n : sub.normals) out.append(vec3(n));
  m.meshindex = out.offset();
  const size_t meshes_at = out.reserve(sub.meshes.size() * sizeof(mdl::Mesh));
  out.align4();
  for (size_t i = 0; i < sub.meshes.size(); ++i) {
    const compiled::Mesh& mesh = sub.meshes[i];
    auto record = zeroed<mdl::Mesh>();
    record.numtris = mesh.triangle_count;
    record.skinref = mesh.skin_ref;
    record.numnorms = mesh.normal_count;
    record.triindex = out.offset();
    write_commands(out, mesh, file);
    out.put_at(meshes_at + i * sizeof(mdl::Mesh), record);
  }
  return m;
}

} // namespace

void write_body_parts(ByteWriter& out, const compiled::Model& model, mdl::Header& header,
                      const std::string& file) {
  header.numbodyparts = int32_t(model.body_parts.size());
  header.bodypartindex = out.offset();
  size_t model_count = 0;
  for (const compiled::BodyPart& part : model.body_parts) model_count += part.models.size();
  const size_t parts_at = out.reserve(model.body_parts.size() * sizeof(mdl::BodyPart));
  const size_t models_at = out.reserve(model_count * sizeof(mdl::Model));
  out.align4();
  size_t next_model = 0;
  for (size_t p = 0; p < model.body_parts.size(); ++p) {
    const compiled::BodyPart& part = model.body_parts[p];
    auto record = zeroed<mdl::BodyPart>();
    copy_name(record.name, sizeof record.name, part.name, "body part name", file);
    record.nummodels = int32_t(part.models.size());
    record.base = part.base;
    record.modelindex = int32_t(models_at + next_model * sizeof(mdl::Model));
    out.put_at(parts_at + p * sizeof(mdl::BodyPart), record);
    for (const compiled::SubModel& sub : part.models)
      out.put_at(models_at + (next_model++) * sizeof(mdl::Model), write_model(out, sub, file));
  }
}

void write_textures(ByteWriter& out, const compiled::Model& model, mdl::Header& header,
                    const std::string& file) {
  header.numtextures = int32_t(model.textures.size());
  header.textureindex = out.offset();
  const size_t descriptors_at = out.reserve(model.textures.size() * sizeof(mdl::Texture));
  out.align4();
  header.numskinref = model.skin_ref_count;
  header.numskinfamilies = int32_t(model.skin_families.size());
  header.skinindex = out.offset();
  for (const auto& row : model.skin_families) {
    if (row.size() != size_t(model.skin_ref_count))
      fail_in_file(file, "a skin family row has " + std::to_string(row.size()) +
                             " entries, expected " + std::to_string(model.skin_ref_count));
    for (int16_t tex : row) out.append(tex);
  }
  out.align4();
  header.texturedataindex = out.offset();
  for (size_t i = 0; i < model.textures.size(); ++i) {
    const compiled::Texture& tex = model.textures[i];
    if (tex.pixels.size() != size_t(tex.width) * size_t(tex.height))
      fail_in_file(file, "texture '" + tex.name + "' has the wrong pixel count");
    auto record = zeroed<mdl::Texture>();
    copy_name(record.name, sizeof record.name, tex.name, "texture name", file);
    record.flags = tex.flags;
    record.width = tex.width;
    record.height = tex.height;
    record.index = out.offset();
    out.put_at(descriptors_at + i * sizeof(mdl::Texture), record);
    out.append_bytes(tex.pixels.data(), tex.pixels.size());
    out.append_bytes(tex.palette.data(), tex.palette.size());
    out.align4();
  }
}

} // namespace gb::serialize
