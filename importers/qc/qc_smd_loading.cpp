// Reading the SMDs a QC names and merging them into one scene: bones united by exact name in
// QC order (studiomdl §8.3, before pruning), meshes and animations remapped to that table.
#include "core/files.h"
#include "core/strings.h"
#include "importers/qc/qc_reader_state.h"
#include "importers/smd/smd_reader.h"

namespace gb::qc {

namespace fs = std::filesystem;

namespace {

std::string join(const std::string& dir, const std::string& name) {
  if (dir.empty()) return normalize_separators(name);
  return normalize_separators(dir) + "/" + normalize_separators(name);
}

// `<cd>/<name>.smd` below the QC's folder; a name that already ends in .smd is also tried as is.
fs::path resolve_smd(ReaderState& state, const QcToken& name) {
  const std::string dir = state.cd ? *state.cd : std::string();
  const std::string with_extension = join(dir, name.text) + ".smd";
  auto found = state.files->find(state.qc_dir, with_extension);
  if (!found && to_lower_ascii(name.text).ends_with(".smd"))
    found = state.files->find(state.qc_dir, join(dir, name.text));
  if (!found)
    fail_at_line(name.file, name.line, name.column,
                 "cannot find SMD '" + name.text + "' (tried " +
                     (state.qc_dir / with_extension).lexically_normal().string() + ")");
  return *found;
}

// A reference SMD is one submodel: the compiler's triangle limit applies as it is read. The
// triangles of an animation SMD are never used: counted, not kept.
Scene parse_file(ReaderState& state, const fs::path& path, bool reference) {
  SmdReadOptions options;
  if (reference) {
    options.max_triangles = state.options.max_triangles_per_mesh;
    options.limit_what = "the limit of one Half-Life submodel";
  } else {
    options.count_only = true;
  }
  Scene smd = parse_smd(state.files->read(path), path.string(), options);
  for (auto& warning : smd.warnings) state.scene.warnings.push_back(std::move(warning));
  return smd;
}

std::string parent_name(const std::vector<Bone>& bones, int bone) {
  int parent = bones[size_t(bone)].parent;
  return parent < 0 ? std::string() : bones[size_t(parent)].name;
}

std::string describe_parent(const std::string& name) {
  return name.empty() ? "no parent" : "parent '" + name + "'";
}

// Same parent name (or both roots), else studiomdl's "illegal parent bone replacement".
void check_parent(ReaderState& state, const SourcePosition& where, const std::string& smd_file,
                  const std::string& bone, const std::string& had, const std::string& now) {
  if (had == now) return;
  std::string text = "illegal parent bone replacement: bone '" + bone + "' has " +
                     describe_parent(now) + " in " + smd_file + " but " + describe_parent(had) +
                     " in the bone table";
  if (!state.options.ignore_parent_errors) fail_at_line(where.file, where.line, where.column, text);
  state.scene.warnings.push_back(where.file + ":" + std::to_string(where.line) + ": " + text +
                                 "; first parent kept");
}

// Scene bone index of every SMD bone, adding bones the table does not have yet.
std::vector<int> merge_bones(ReaderState& state, const Scene& smd, const SourcePosition& where,
                             const std::string& smd_file) {
  std::vector<int> map(smd.bones.size());
  for (size_t i = 0; i < smd.bones.size(); ++i) {
    const Bone& source = smd.bones[i];
    const std::string parent = parent_name(smd.bones, int(i));
    int existing = find_bone(state.scene, source.name);
    if (existing >= 0) {
      check_parent(state, where, smd_file, source.name, parent_name(state.scene.bones, existing),
                   parent);
      map[i] = existing;
      continue;
    }
    Bone bone;
    bone.name = source.name;
    bone.parent = parent.empty() ? -1 : find_bone(state.scene, parent);
    bone.rest = source.rest;
    state.scene.bones.push_back(bone);
    map[i] = int(state.scene.bones.size()) - 1;
  }
  return map;
}

void remap_vertex(Vertex& vertex, const std::vector<int>& bones) {
  auto remap = [&](int bone) {
    return bone >= 0 && size_t(bone) < bones.size() ? bones[size_t(bone)] : 0;
  };
  vertex.bone = remap(vertex.bone);
  for (auto& weight : vertex.weights) weight.bone = remap(weight.bone);
}

} // namespace

int load_mesh(ReaderState& state, const QcToken& name) {
  if (state.fragment)
    fail_at_line(name.file, name.line, name.column,
                 "a QC fragment cannot add reference meshes (\"" + name.text +
                     "\"): the converted model brings its own");
  const fs::path path = resolve_smd(state, name);
  const std::string key = path.lexically_normal().string();
  if (auto it = state.mesh_by_path.find(key); it != state.mesh_by_path.end()) return it->second;
  const Scene smd = parse_file(state, path, true);
  const SourcePosition where = position_of(name);
  const std::vector<int> bones = merge_bones(state, smd, where, path.string());

  LoadedMesh loaded;
  loaded.has_bone.assign(state.scene.bones.size(), 0);
  loaded.pose.resize(state.scene.bones.size());
  for (size_t i = 0; i < smd.bones.size(); ++i) {
    loaded.has_bone[size_t(bones[i])] = 1;
    loaded.pose[size_t(bones[i])] = smd.bones[i].rest;
  }

  Mesh mesh;
  mesh.name = name.text;
  const MaterialOrigin origin{where, path.string(), path.parent_path()};
  for (const Mesh& source : smd.meshes) {
    for (Triangle triangle : source.triangles) {
      triangle.material =
          use_material(state, smd.materials[size_t(triangle.material)].name, origin);
      for (Vertex& corner : triangle.corners) remap_vertex(corner, bones);
      mesh.triangles.push_back(std::move(triangle));
    }
  }
  state.scene.meshes.push_back(std::move(mesh));
  state.meshes.push_back(std::move(loaded));
  const int index = int(state.scene.meshes.size()) - 1;
  state.mesh_by_path[key] = index;
  return index;
}

// In a fragment, animations are the converted model's own, named as its sequences or as the
// source's animations (ASCII case ignored).
static int fragment_animation(const ReaderState& state, const QcToken& name) {
  const Scene& scene = state.scene;
  for (const Sequence& sequence : scene.game.sequences)
    if (equals_ignore_case(sequence.name, name.text) && !sequence.blends.empty())
      return sequence.blends.front();
  std::string known;
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    if (equals_ignore_case(scene.animations[a].name, name.text)) return int(a);
    known += (a ? ", " : "") + scene.animations[a].name;
  }
  fail_at_line(name.file, name.line, name.column,
               "the model has no animation called \"" + name.text + "\" (it has: " + known + ")");
}

int load_animation(ReaderState& state, const QcToken& name) {
  if (state.fragment) return fragment_animation(state, name);
  const fs::path path = resolve_smd(state, name);
  const std::string key = path.lexically_normal().string();
  if (auto it = state.animation_by_path.find(key); it != state.animation_by_path.end())
    return it->second;
  LoadedAnimation loaded;
  loaded.smd = parse_file(state, path, false);
  loaded.where = position_of(name);
  loaded.file = path.string();
  Animation placeholder; // filled by finish_animations once the bone table is final
  placeholder.name = name.text;
  state.scene.animations.push_back(std::move(placeholder));
  state.animations.push_back(std::move(loaded));
  const int index = int(state.scene.animations.size()) - 1;
  state.animation_by_path[key] = index;
  return index;
}

void finish_meshes(ReaderState& state) {
  const size_t bone_count = state.scene.bones.size();
  for (size_t m = 0; m < state.scene.meshes.size(); ++m) {
    const LoadedMesh& loaded = state.meshes[m];
    auto& bind = state.scene.meshes[m].bind_pose;
    bind.resize(bone_count);
    for (size_t b = 0; b < bone_count; ++b) {
      const bool has = b < loaded.has_bone.size() && loaded.has_bone[b];
      bind[b] = has ? loaded.pose[b] : state.scene.bones[b].rest;
    }
  }
}

namespace {

// Scene bone of each SMD bone (-1 = dropped, with a warning), parents checked.
std::vector<int> match_animation_bones(ReaderState& state, const LoadedAnimation& loaded,
                                       const std::string& name) {
  const Scene& smd = loaded.smd;
  std::vector<int> map(smd.bones.size(), -1);
  for (size_t i = 0; i < smd.bones.size(); ++i) {
    int bone = find_bone(state.scene, smd.bones[i].name);
    if (bone < 0) {
      state.scene.warnings.push_back(loaded.where.file + ":" + std::to_string(loaded.where.line) +
                                     ": bone '" + smd.bones[i].name + "' of animation '" + name +
                                     "' is in no reference SMD; dropped");
      continue;
    }
    check_parent(state, loaded.where, loaded.file, smd.bones[i].name,
                 parent_name(state.scene.bones, bone), parent_name(smd.bones, int(i)));
    map[i] = bone;
  }
  return map;
}

} // namespace

void finish_animations(ReaderState& state) {
  const int bone_count = int(state.scene.bones.size());
  for (size_t a = 0; a < state.scene.animations.size(); ++a) {
    const LoadedAnimation& loaded = state.animations[a];
    Animation& out = state.scene.animations[a];
    const std::vector<int> map = match_animation_bones(state, loaded, out.name);
    out.bone_count = bone_count;
    out.bone_present.assign(size_t(bone_count), 0);
    if (loaded.smd.animations.empty()) continue; // no time block: no frames
    const Animation& source = loaded.smd.animations.front();
    out.fps = source.fps;
    out.first_frame = source.first_frame;
    const int frames = source.frame_count();
    out.poses.resize(size_t(frames) * size_t(bone_count));
    for (int f = 0; f < frames; ++f)
      for (int b = 0; b < bone_count; ++b) out.pose(f, b) = state.scene.bones[size_t(b)].rest;
    for (size_t i = 0; i < map.size(); ++i) {
      if (map[i] < 0 || !source.bone_present[i]) continue;
      out.bone_present[size_t(map[i])] = 1;
      for (int f = 0; f < frames; ++f) out.pose(f, map[i]) = source.pose(f, int(i));
    }
  }
}

} // namespace gb::qc
