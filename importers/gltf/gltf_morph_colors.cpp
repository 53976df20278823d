// Morph targets (applied at their default weights, then dropped) and COLOR_0 vertex colours:
// GoldSrc has neither, so the shape the artist sees at rest and the colours core/textures
// bakes into textures are what survive.
#include "importers/gltf/gltf_internal.h"

#include <algorithm>
#include <cmath>

namespace gb::gltf_in {

std::vector<glm::vec3> vec3s(const AccessorData& data) {
  std::vector<glm::vec3> out;
  for (size_t v = 0; v < data.count; ++v)
    out.push_back({float(data.at(v, 0)), float(data.at(v, 1)), float(data.at(v, 2))});
  return out;
}

// Morph targets at the mesh's default weights added to the base shape: what the artist sees
// in the editor at rest is what the engine gets (GoldSrc has no morph targets).
void apply_morph_targets(const Context& ctx, const tinygltf::Primitive& p, const std::string& where,
                         const std::vector<double>& weights, std::vector<glm::vec3>& positions,
                         std::vector<glm::vec3>& normals) {
  for (size_t t = 0; t < p.targets.size() && t < weights.size(); ++t) {
    const float weight = float(weights[t]);
    if (weight == 0.0f || !std::isfinite(weight)) continue;
    const std::string target = where + " morph target " + std::to_string(t);
    for (auto [name, base] : {std::pair{"POSITION", &positions}, std::pair{"NORMAL", &normals}}) {
      const auto found = p.targets[t].find(name);
      if (found == p.targets[t].end() || base->empty()) continue;
      const AccessorData delta =
          read_accessor(ctx, found->second, std::string(name) + " of " + target);
      if (delta.components != 3 || delta.count != base->size())
        ctx.fail(target + ": " + name + " has " + std::to_string(delta.count) +
                 " elements, expected " + std::to_string(base->size()) + " of 3 components");
      const std::vector<glm::vec3> d = vec3s(delta);
      for (size_t v = 0; v < base->size(); ++v) (*base)[v] += weight * d[v];
    }
  }
}

std::vector<glm::vec4> read_colors(const Context& ctx, const tinygltf::Primitive& p,
                                   const std::string& where, size_t count) {
  std::vector<glm::vec4> out;
  if (!p.attributes.count("COLOR_0")) return out;
  const AccessorData c = read_accessor(ctx, p.attributes.at("COLOR_0"), "COLOR_0 of " + where);
  if ((c.components != 3 && c.components != 4) || c.count != count)
    ctx.fail(where + ": COLOR_0 has " + std::to_string(c.count) + " elements of " +
             std::to_string(c.components) + " components, expected " + std::to_string(count) +
             " of 3 or 4");
  for (size_t v = 0; v < count; ++v)
    out.push_back({float(c.at(v, 0)), float(c.at(v, 1)), float(c.at(v, 2)),
                   c.components == 4 ? float(c.at(v, 3)) : 1.0f});
  return out;
}

// The weights a mesh instance shows: the node's, else the mesh's defaults (glTF 2.0 §3.7.2.2).
std::vector<double> morph_weights(Context& ctx, const tinygltf::Node& node, size_t mesh) {
  const tinygltf::Mesh& source = ctx.model.meshes[mesh];
  size_t targets = 0;
  for (const tinygltf::Primitive& p : source.primitives)
    targets = std::max(targets, p.targets.size());
  if (targets == 0) return {};
  std::vector<double> weights = node.weights.empty() ? source.weights : node.weights;
  weights.resize(targets, 0.0);
  std::string list;
  for (double w : weights) list += (list.empty() ? "" : ", ") + std::to_string(float(w));
  const bool any = std::any_of(weights.begin(), weights.end(), [](double w) { return w != 0.0; });
  ctx.warn_once("morph" + std::to_string(mesh),
                "mesh " + std::to_string(mesh) + " (" + source.name +
                    "): " + std::to_string(targets) +
                    " morph targets dropped (Half-Life models have " + "none)" +
                    (any ? ", their default weights (" + list + ") applied to the base shape"
                         : "; all default weights are 0, so the base shape is kept"));
  return weights;
}

} // namespace gb::gltf_in
