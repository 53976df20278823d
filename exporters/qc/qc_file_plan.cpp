#include "exporters/qc/qc_file_plan.h"

#include "core/files.h"
#include "core/strings.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace gb::qcw {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxEscapeDepth = 8;

std::vector<std::string> components(const std::string& name) {
  std::vector<std::string> parts;
  std::string text = normalize_separators(name);
  size_t start = 0;
  while (start <= text.size()) {
    size_t slash = std::min(text.find('/', start), text.size());
    parts.push_back(text.substr(start, slash - start));
    start = slash + 1;
  }
  return parts;
}

// How many folders above its start the path climbs at its highest point.
int escape_depth(const std::string& name) {
  int depth = 0, lowest = 0;
  for (const auto& part : components(name)) {
    if (part == "..")
      lowest = std::min(lowest, --depth);
    else if (part != "." && !part.empty())
      ++depth;
  }
  return -lowest;
}

bool is_bad_char(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return u < 32 || c == '"' || c == ':' || c == '*' || c == '?' || c == '<' || c == '>' || c == '|';
}

std::string sanitize(const std::string& name, const std::string& fallback) {
  std::string joined;
  for (auto part : components(name)) {
    for (char& c : part)
      if (is_bad_char(c)) c = '_';
    if (part.empty() || part == "." || part == "..") continue;
    joined += (joined.empty() ? "" : "/") + part;
  }
  return joined.empty() ? fallback : joined;
}

std::string key_of(const fs::path& path) {
  return to_lower_ascii(path.lexically_normal().generic_string());
}

// `name` with "_2", "_3", ... before its extension until `taken` says no.
template <class Taken> std::string make_unique(const std::string& name, Taken taken) {
  if (!taken(name)) return name;
  const fs::path path(name);
  const std::string ext = path.extension().string();
  const std::string stem = name.substr(0, name.size() - ext.size());
  for (int n = 2;; ++n) {
    std::string candidate = stem + "_" + std::to_string(n) + ext;
    if (!taken(candidate)) return candidate;
  }
}

// The animation a reader gets from the reference SMD of `mesh` read as an animation.
bool mesh_file_serves(const Scene& scene, int mesh, const Animation& animation) {
  if (animation.first_frame != 0 || animation.frame_count() != 1 || animation.fps != 30.0f)
    return false;
  if (animation.bone_count != int(scene.bones.size())) return false;
  for (uint8_t present : animation.bone_present)
    if (!present) return false;
  return animation.poses == scene.meshes[size_t(mesh)].bind_pose;
}

struct SmdNaming {
  FilePlan& plan;
  std::set<std::string> used; // lower-case file keys
  std::vector<std::string> mesh_names, animation_names;
};

void choose_smd_names(FilePlan& plan, SmdNaming& naming) {
  Scene& scene = plan.scene;
  naming.mesh_names.assign(scene.meshes.size(), {});
  naming.animation_names.assign(scene.animations.size(), {});
  for (const auto& part : scene.game.body_parts)
    for (const auto& model : part.models)
      if (model.mesh >= 0 && naming.mesh_names[size_t(model.mesh)].empty())
        naming.mesh_names[size_t(model.mesh)] = model.name.empty() ? "mesh" : model.name;
  for (const auto& seq : scene.game.sequences)
    for (int blend : seq.blends)
      naming.animation_names[size_t(blend)] = scene.animations[size_t(blend)].name;
  int depth = 0;
  for (auto* names : {&naming.mesh_names, &naming.animation_names})
    for (auto& name : *names) {
      if (name.empty()) continue;
      if (!is_safe_name(name)) name = sanitize(name, "smd");
      depth = std::max(depth, escape_depth(name));
    }
  plan.cd.clear();
  for (int i = 0; i < depth; ++i) plan.cd += (plan.cd.empty() ? "" : "/") + std::string("cd");
  if (plan.cd.empty()) plan.cd = "./";
}

fs::path smd_file(const FilePlan& plan, const std::string& name) {
  return (fs::path(plan.cd) / (normalize_separators(name) + ".smd")).lexically_normal();
}

void assign_smd_files(FilePlan& plan, SmdNaming& naming) {
  Scene& scene = plan.scene;
  auto taken = [&](const std::string& name) {
    return naming.used.count(key_of(smd_file(plan, name))) > 0;
  };
  plan.write_mesh.assign(scene.meshes.size(), 0);
  plan.mesh_files.assign(scene.meshes.size(), {});
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    std::string& name = naming.mesh_names[m];
    if (name.empty()) continue;
    name = make_unique(name, taken);
    plan.write_mesh[m] = 1;
    plan.mesh_files[m] = smd_file(plan, name);
    naming.used.insert(key_of(plan.mesh_files[m]));
  }
  plan.write_animation.assign(scene.animations.size(), 0);
  plan.animation_files.assign(scene.animations.size(), {});
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    std::string& name = naming.animation_names[a];
    if (name.empty()) continue;
    // A reference SMD may double as a one-frame animation (cube.qc does this).
    bool shared = false;
    for (size_t m = 0; m < scene.meshes.size() && !shared; ++m)
      shared = plan.write_mesh[m] && key_of(smd_file(plan, name)) == key_of(plan.mesh_files[m]) &&
               mesh_file_serves(scene, int(m), scene.animations[a]);
    if (!shared) {
      name = make_unique(name, taken);
      plan.write_animation[a] = 1;
      plan.animation_files[a] = smd_file(plan, name);
      naming.used.insert(key_of(plan.animation_files[a]));
    }
    scene.animations[a].name = name;
  }
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    if (plan.write_mesh[m]) scene.meshes[m].name = naming.mesh_names[m];
  for (auto& part : scene.game.body_parts)
    for (auto& model : part.models)
      if (model.mesh >= 0) model.name = naming.mesh_names[size_t(model.mesh)];
}

Image placeholder_image(const Material& material, const std::string& name) {
  Image image;
  image.name = name;
  image.width = image.height = 8;
  image.format = PixelFormat::Indexed8;
  image.pixels.assign(64, 0);
  for (int c = 0; c < 3; ++c)
    image.palette[size_t(c)] =
        uint8_t(std::lround(std::clamp(material.base_color[c], 0.0f, 1.0f) * 255.0f));
  return image;
}

std::string leaf_of(const std::string& name) {
  return components(name).back();
}

std::string dir_of(const std::string& name) {
  std::string text = normalize_separators(name);
  size_t slash = text.rfind('/');
  return slash == std::string::npos ? std::string() : text.substr(0, slash + 1);
}

// The texture name for a material: its own when safe and a .bmp (studiomdl loads nothing
// else), otherwise the same stem with .bmp.
std::string texture_name(const Material& material) {
  const bool usable = is_safe_name(material.name) && escape_depth(material.name) == 0 &&
                      material.name.find("..") == std::string::npos;
  const std::string name = usable ? material.name : sanitize(material.name, "texture");
  const std::string leaf = leaf_of(name);
  if (to_lower_ascii(leaf).ends_with(".bmp")) return name;
  return dir_of(name) + sanitize(fs::path(leaf).stem().string(), "texture") + ".bmp";
}

void assign_texture_files(FilePlan& plan) {
  Scene& scene = plan.scene;
  std::map<std::string, int> image_of_key; // file key -> image index
  plan.image_files.assign(scene.images.size(), {});
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    Material& material = scene.materials[m];
    if (material.image < 0) {
      std::string name = sanitize(fs::path(leaf_of(material.name)).stem().string(), "texture");
      scene.images.push_back(placeholder_image(material, name + ".bmp"));
      plan.image_files.emplace_back();
      material.image = int(scene.images.size()) - 1;
    }
    const Image& image = scene.images[size_t(material.image)];
    std::string name = texture_name(material);
    auto file_of = [&](const std::string& n) {
      std::string text = normalize_separators(n);
      // The image keeps the spelling of the file it came from (the reader ignores case).
      if (equals_ignore_case(leaf_of(text), image.name)) text = dir_of(text) + image.name;
      return fs::path(text).lexically_normal();
    };
    auto taken = [&](const std::string& n) {
      auto it = image_of_key.find(key_of(file_of(n)));
      if (it != image_of_key.end() && it->second != material.image) return true;
      for (size_t other = 0; other < m; ++other)
        if (equals_ignore_case(scene.materials[other].name, n)) return true;
      return false;
    };
    name = make_unique(name, taken);
    material.name = name;
    const fs::path file = file_of(name);
    if (image_of_key.emplace(key_of(file), material.image).second) {
      if (plan.image_files[size_t(material.image)].empty())
        scene.images[size_t(material.image)].name = file.filename().string();
      plan.image_files[size_t(material.image)].push_back(file);
    }
  }
}

} // namespace

bool is_safe_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.front() == '\\') return false;
  if (std::any_of(name.begin(), name.end(), is_bad_char)) return false;
  const auto parts = components(name);
  for (const auto& part : parts)
    if (part.empty()) return false;
  if (parts.back() == "." || parts.back() == "..") return false;
  return escape_depth(name) <= kMaxEscapeDepth;
}

FilePlan plan_files(const Scene& scene) {
  FilePlan plan;
  plan.scene = scene;
  plan.renames = make_names_compilable(plan.scene);
  SmdNaming naming{plan, {}, {}, {}};
  choose_smd_names(plan, naming);
  assign_smd_files(plan, naming);
  assign_texture_files(plan);
  return plan;
}

} // namespace gb::qcw
