// Reference and animation SMDs in the form studiomdl reads: LF only, `version 1`, no blank
// lines (studiomdl misreads them), quoted bone names, unquoted texture lines (studiomdl takes
// the whole line as the name, quotes included).
#include "exporters/smd/smd_writer.h"

#include "exporters/smd/smd_text.h"

#include "core/error.h"
#include "core/strings.h"

#include <algorithm>

namespace gb {

namespace {

bool has_line_break(std::string_view text) {
  return text.find_first_of("\r\n") != std::string_view::npos;
}

void write_nodes(const Scene& scene, const std::string& target, smd::SmdText& out) {
  out.line("version 1");
  out.line("nodes");
  for (size_t i = 0; i < scene.bones.size(); ++i) {
    const Bone& bone = scene.bones[i];
    if (bone.name.find('"') != std::string::npos || has_line_break(bone.name))
      fail_in_file(target, "bone name '" + bone.name +
                               "' holds a quote or a line break, which "
                               "an SMD cannot carry");
    if (bone.parent < -1 || bone.parent >= int(i))
      fail_in_file(target, "bone '" + bone.name + "' has parent " + std::to_string(bone.parent) +
                               ", which is not listed before it");
    out.integer(int(i));
    out.word(" ");
    out.quoted(bone.name);
    out.integer(bone.parent);
    out.end_line();
  }
  out.line("end");
}

void write_pose(int bone, const BonePose& pose, smd::SmdText& out) {
  out.integer(bone);
  out.number(pose.position.x);
  out.number(pose.position.y);
  out.number(pose.position.z);
  out.number(pose.rotation.x);
  out.number(pose.rotation.y);
  out.number(pose.rotation.z);
  out.end_line();
}

void check_bone(int bone, const Scene& scene, const std::string& target, size_t triangle) {
  if (bone < 0 || bone >= int(scene.bones.size()))
    fail_in_file(target, "triangle " + std::to_string(triangle) + " uses bone " +
                             std::to_string(bone) + ", which the scene does not have");
}

void write_vertex(const Vertex& vertex, const Scene& scene, const std::string& target,
                  size_t triangle, const SmdWriteOptions& options, smd::SmdText& out) {
  check_bone(vertex.bone, scene, target, triangle);
  out.integer(vertex.bone);
  out.number(vertex.position.x);
  out.number(vertex.position.y);
  out.number(vertex.position.z);
  out.number(vertex.normal.x);
  out.number(vertex.normal.y);
  out.number(vertex.normal.z);
  out.number(vertex.uv.x);
  out.number(vertex.uv.y);
  // No links for rigid vertices: a plain 9-field line reads back with empty weights.
  if (options.weight_links && !vertex.weights.empty()) {
    out.integer(int(vertex.weights.size()));
    for (const BoneWeight& weight : vertex.weights) {
      check_bone(weight.bone, scene, target, triangle);
      out.integer(weight.bone);
      out.number(weight.weight);
    }
  }
  out.end_line();
}

const std::string& texture_line(const Scene& scene, const Triangle& triangle,
                                const std::string& target, size_t index) {
  if (triangle.material < 0 || triangle.material >= int(scene.materials.size()))
    fail_in_file(target, "triangle " + std::to_string(index) + " uses material " +
                             std::to_string(triangle.material) + ", which the scene does not have");
  const std::string& name = scene.materials[size_t(triangle.material)].name;
  // An empty name makes studiomdl skip the triangle; "end" would end the block.
  if (name.empty() || has_line_break(name) || equals_ignore_case(name, "end"))
    fail_in_file(target, "material " + std::to_string(triangle.material) + " name '" + name +
                             "' cannot be an SMD texture line");
  return name;
}

void write_triangles(const Scene& scene, const Mesh& mesh, const std::string& target,
                     const SmdWriteOptions& options, smd::SmdText& out) {
  out.line("triangles");
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& triangle = mesh.triangles[t];
    out.line(texture_line(scene, triangle, target, t));
    for (const Vertex& vertex : triangle.corners)
      write_vertex(vertex, scene, target, t, options, out);
  }
  out.line("end");
}

} // namespace

std::string write_smd_reference(const Scene& scene, int mesh, const SmdWriteOptions& options) {
  if (mesh < 0 || mesh >= int(scene.meshes.size()))
    fail_in_file("SMD export", "mesh " + std::to_string(mesh) + " does not exist");
  const Mesh& source = scene.meshes[size_t(mesh)];
  const std::string target = source.name + ".smd";
  smd::SmdText out(options.lossless);
  out.reserve(256 + scene.bones.size() * 80 + source.triangles.size() * 300);
  write_nodes(scene, target, out);
  out.line("skeleton");
  out.line("time 0");
  for (size_t b = 0; b < scene.bones.size(); ++b)
    write_pose(int(b), b < source.bind_pose.size() ? source.bind_pose[b] : scene.bones[b].rest,
               out);
  out.line("end");
  write_triangles(scene, source, target, options, out);
  return out.take();
}

std::string write_smd_animation(const Scene& scene, int animation, const SmdWriteOptions& options) {
  if (animation < 0 || animation >= int(scene.animations.size()))
    fail_in_file("SMD export", "animation " + std::to_string(animation) + " does not exist");
  const Animation& source = scene.animations[size_t(animation)];
  const std::string target = source.name + ".smd";
  const size_t bones = scene.bones.size();
  if (size_t(source.bone_count) != bones || source.poses.size() % std::max<size_t>(bones, 1) != 0)
    fail_in_file(target, "animation has " + std::to_string(source.bone_count) +
                             " bones per frame, the scene " + std::to_string(bones));
  smd::SmdText out(options.lossless);
  out.reserve(256 + bones * 80 + source.poses.size() * 80);
  write_nodes(scene, target, out);
  out.line("skeleton");
  for (int frame = 0; frame < source.frame_count(); ++frame) {
    out.word("time");
    out.integer(source.first_frame + frame);
    out.end_line();
    // studiomdl zeroes a bone missing from a time block, whereas an absent bone in the scene
    // means "at its rest pose": so absent bones are written with the rest pose.
    for (size_t b = 0; b < bones; ++b) {
      const bool present = b < source.bone_present.size() && source.bone_present[b];
      write_pose(int(b), present ? source.pose(frame, int(b)) : scene.bones[b].rest, out);
    }
  }
  out.line("end");
  return out.take();
}

} // namespace gb
