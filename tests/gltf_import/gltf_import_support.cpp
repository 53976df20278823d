#include "tests/gltf_import/gltf_import_support.h"

#include "core/math.h"

#include <cstring>
#include <fstream>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

namespace gb::test {

size_t triangle_count(const Scene& scene) {
  size_t count = 0;
  for (const Mesh& mesh : scene.meshes) count += mesh.triangles.size();
  return count;
}

tinygltf::Model load_with_tinygltf(const std::filesystem::path& file) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = file.extension() == ".glb"
                      ? loader.LoadBinaryFromFile(&model, &error, &warning, file.string())
                      : loader.LoadASCIIFromFile(&model, &error, &warning, file.string());
  EXPECT_TRUE(ok) << file << ": " << error;
  return model;
}

namespace {

const uint8_t* element(const tinygltf::Model& model, const tinygltf::Accessor& a, size_t i,
                       size_t size) {
  const tinygltf::BufferView& view = model.bufferViews.at(size_t(a.bufferView));
  const size_t stride = view.byteStride ? view.byteStride : size;
  return model.buffers.at(size_t(view.buffer)).data.data() + view.byteOffset + a.byteOffset +
         i * stride;
}

} // namespace

std::vector<float> float_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(size_t(index));
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const size_t n = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  std::vector<float> values(a.count * n);
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&values[i * n], element(model, a, i, n * 4), n * 4);
  return values;
}

std::vector<uint32_t> uint_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& a = model.accessors.at(size_t(index));
  const size_t n = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
  const size_t size = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
  std::vector<uint32_t> values;
  for (size_t i = 0; i < a.count; ++i) {
    const uint8_t* p = element(model, a, i, n * size);
    for (size_t c = 0; c < n; ++c) {
      uint32_t v = 0;
      std::memcpy(&v, p + c * size, size); // little-endian host
      values.push_back(v);
    }
  }
  return values;
}

namespace {

struct Local {
  glm::vec3 t{0.0f};
  glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 s{1.0f};
  bool matrix = false;
  glm::mat4 m{1.0f};
};

std::vector<Local> node_locals(const tinygltf::Model& model) {
  std::vector<Local> locals(model.nodes.size());
  for (size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    Local& l = locals[n];
    if (node.matrix.size() == 16) {
      l.matrix = true;
      for (int i = 0; i < 16; ++i) l.m[i / 4][i % 4] = float(node.matrix[size_t(i)]);
    }
    if (node.translation.size() == 3)
      l.t = {float(node.translation[0]), float(node.translation[1]), float(node.translation[2])};
    if (node.rotation.size() == 4)
      l.r = glm::quat(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]),
                      float(node.rotation[2]));
    if (node.scale.size() == 3)
      l.s = {float(node.scale[0]), float(node.scale[1]), float(node.scale[2])};
  }
  return locals;
}

glm::mat4 matrix_of(const Local& l) {
  if (l.matrix) return l.m;
  glm::mat4 m = glm::mat4_cast(glm::normalize(l.r));
  m[0] *= l.s.x;
  m[1] *= l.s.y;
  m[2] *= l.s.z;
  m[3] = glm::vec4(l.t, 1.0f);
  return m;
}

void visit(const tinygltf::Model& model, const std::vector<Local>& locals, int node,
           const glm::mat4& parent, std::vector<glm::mat4>& world) {
  world[size_t(node)] = parent * matrix_of(locals[size_t(node)]);
  for (int child : model.nodes[size_t(node)].children)
    visit(model, locals, child, world[size_t(node)], world);
}

std::vector<glm::mat4> worlds(const tinygltf::Model& model, const std::vector<Local>& locals) {
  std::vector<glm::mat4> world(model.nodes.size(), glm::mat4(1.0f));
  std::vector<bool> child(model.nodes.size(), false);
  for (const auto& node : model.nodes)
    for (int c : node.children) child[size_t(c)] = true;
  for (size_t n = 0; n < model.nodes.size(); ++n)
    if (!child[n]) visit(model, locals, int(n), glm::mat4(1.0f), world);
  return world;
}

} // namespace

std::vector<glm::mat4> gltf_world_matrices(const tinygltf::Model& model) {
  return worlds(model, node_locals(model));
}

std::vector<glm::mat4> gltf_world_matrices_at_first_key(const tinygltf::Model& model, int a) {
  std::vector<Local> locals = node_locals(model);
  const tinygltf::Animation& animation = model.animations.at(size_t(a));
  for (const auto& channel : animation.channels) {
    const auto& sampler = animation.samplers.at(size_t(channel.sampler));
    const std::vector<float> out = float_accessor(model, sampler.output);
    const size_t first = sampler.interpolation == "CUBICSPLINE" ? 1 : 0;
    Local& l = locals.at(size_t(channel.target_node));
    if (channel.target_path == "translation")
      l.t = {out[first * 3], out[first * 3 + 1], out[first * 3 + 2]};
    if (channel.target_path == "scale")
      l.s = {out[first * 3], out[first * 3 + 1], out[first * 3 + 2]};
    if (channel.target_path == "rotation")
      l.r = glm::quat(out[first * 4 + 3], out[first * 4], out[first * 4 + 1], out[first * 4 + 2]);
  }
  return worlds(model, locals);
}

glm::vec3 pose_vertex(const Scene& scene, const Mesh& mesh, const Vertex& v,
                      const Animation& animation, int frame) {
  std::vector<BonePose> poses;
  for (size_t b = 0; b < scene.bones.size(); ++b) poses.push_back(animation.pose(frame, int(b)));
  const std::vector<glm::mat4> posed = world_matrices(scene.bones, poses);
  const std::vector<glm::mat4> bind = world_matrices(scene.bones, mesh.bind_pose);
  glm::vec3 sum(0.0f);
  for (const BoneWeight& w : v.weights)
    sum += w.weight * glm::vec3(posed[size_t(w.bone)] * glm::inverse(bind[size_t(w.bone)]) *
                                glm::vec4(v.position, 1.0f));
  return sum;
}

std::filesystem::path write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

} // namespace gb::test
