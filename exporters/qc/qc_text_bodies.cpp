// Body parts, $texrendermode and $texturegroup, placed so that a reader creating materials in
// order of first reference (SMD triangles as each body is read, then these commands) numbers
// them as the scene does: a material the scene lists before a body's own textures is named by
// a $texrendermode in front of that body.
#include "core/strings.h"
#include "exporters/qc/qc_text.h"

#include <optional>
#include <set>

namespace gb::qcw {

namespace {

struct RenderMode {
  uint32_t flag;
  const char* name;
};
constexpr RenderMode kModes[] = {{kAdditive, "additive"},   {kMasked, "masked"},
                                 {kFlatshade, "flatshade"}, {kFullbright, "fullbright"},
                                 {kChrome, "chrome"},       {kNoMips, "nomips"}};

// Flags the reader sets by itself (a name with "chrome" in it) need no command.
uint32_t written_flags(const Material& material) {
  uint32_t implied = contains_ignore_case(material.name, "chrome") ? (kChrome | kFlatshade) : 0;
  return material.flags & ~implied;
}

class BodyWriter {
public:
  BodyWriter(const FilePlan& plan, std::string& out) : scene_(plan.scene), out_(out) {}

  void write() {
    for (const auto& part : scene_.game.body_parts) {
      std::vector<int> fresh = new_materials(part);
      name_materials_before(fresh);
      write_part(part);
      introduced_.insert(fresh.begin(), fresh.end());
    }
    name_remaining_materials();
    for (size_t m = 0; m < scene_.materials.size(); ++m)
      if (!moded_.count(int(m))) render_modes(int(m));
    for (size_t g = 0; g < scene_.game.texture_groups.size(); ++g)
      if (!groups_written_.count(g)) texture_group(g);
  }

private:
  // Materials this part's meshes use first, in the order a reader meets them.
  std::vector<int> new_materials(const BodyPart& part) const {
    std::vector<int> fresh;
    std::set<int> seen;
    for (const auto& model : part.models) {
      if (model.mesh < 0) continue;
      for (const auto& triangle : scene_.meshes[size_t(model.mesh)].triangles)
        if (!introduced_.count(triangle.material) && seen.insert(triangle.material).second)
          fresh.push_back(triangle.material);
    }
    return fresh;
  }

  int next_unintroduced() {
    while (next_ < int(scene_.materials.size()) && introduced_.count(next_)) ++next_;
    return next_;
  }

  void name_materials_before(const std::vector<int>& fresh) {
    for (int m = next_unintroduced(); m < int(scene_.materials.size()); m = next_unintroduced()) {
      if (!fresh.empty() && fresh.front() == m) return;
      if (!written_flags(scene_.materials[size_t(m)])) return;
      render_modes(m);
      introduced_.insert(m);
    }
  }

  void name_remaining_materials() {
    for (int m = next_unintroduced(); m < int(scene_.materials.size()); m = next_unintroduced()) {
      if (written_flags(scene_.materials[size_t(m)])) {
        render_modes(m);
      } else if (auto group = group_with(m)) {
        texture_group(*group);
      }
      introduced_.insert(m);
    }
  }

  std::optional<size_t> group_with(int material) const {
    for (size_t g = 0; g < scene_.game.texture_groups.size(); ++g)
      for (const auto& family : scene_.game.texture_groups[g].families)
        for (int m : family)
          if (m == material && !groups_written_.count(g)) return g;
    return std::nullopt;
  }

  void render_modes(int m) {
    const Material& material = scene_.materials[size_t(m)];
    for (const auto& mode : kModes)
      if (written_flags(material) & mode.flag)
        out_ += "$texrendermode " + quote(material.name) + " " + mode.name + "\n";
    moded_.insert(m);
  }

  void texture_group(size_t g) {
    const TextureGroup& group = scene_.game.texture_groups[g];
    out_ += "$texturegroup " + quote(group.name) + "\n{\n";
    for (const auto& family : group.families) {
      out_ += "  {";
      for (int m : family) {
        out_ += " " + quote(scene_.materials[size_t(m)].name);
        introduced_.insert(m);
      }
      out_ += " }\n";
    }
    out_ += "}\n";
    groups_written_.insert(g);
  }

  std::string model_text(const BodyModel& model) const {
    std::string text = quote(model.name);
    if (model.reverse) text += " reverse";
    if (model.scale != 1.0f) text += " scale " + format_float(model.scale);
    return text;
  }

  void write_part(const BodyPart& part) {
    if (part.models.size() == 1 && part.models[0].mesh >= 0) {
      out_ += "$body " + quote(part.name) + " " + model_text(part.models[0]) + "\n";
      return;
    }
    out_ += "$bodygroup " + quote(part.name) + "\n{\n";
    for (const auto& model : part.models)
      out_ += model.mesh < 0 ? "  blank\n" : "  studio " + model_text(model) + "\n";
    out_ += "}\n";
  }

  const Scene& scene_;
  std::string& out_;
  std::set<int> introduced_;
  std::set<int> moded_;
  std::set<size_t> groups_written_;
  int next_ = 0;
};

} // namespace

void write_bodies(const FilePlan& plan, std::string& out) {
  BodyWriter(plan, out).write();
}

} // namespace gb::qcw
