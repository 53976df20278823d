// Names a written QC can carry and the compiler accepts. A decompiled model holds whatever its
// bytes said: an empty sequence label (written as `$sequence ""` with no SMD), a 32-byte label
// or a 64-byte texture name without its NUL, a bone name holding a quote. Each such name is
// replaced (characters a quoted QC token or an SMD line cannot hold become '_', then the name
// is cut to its field and made unique ignoring case, as the compiler compares), references to
// renamed bones follow, and every renaming is reported.
#include "exporters/qc/qc_file_plan.h"

#include "core/strings.h"
#include "core/to_goldsrc/safe_names.h"
#include "formats/mdl/mdl_layout.h"

#include <algorithm>
#include <map>
#include <set>

namespace gb::qcw {
namespace {

constexpr size_t kMaxShort = size_t(mdl::kShortName) - 1; // bones, sequence labels
constexpr size_t kMaxLong = size_t(mdl::kLongName) - 1;   // texture names

// Quotes, control bytes and DEL cannot sit inside a quoted QC token or an SMD name.
std::string carried(std::string_view name, size_t max_length, std::string_view fallback) {
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    out += byte < 0x20 || byte == 0x7F || c == '"' ? '_' : c;
  }
  if (out.size() > max_length) out.resize(max_length);
  return out.empty() ? std::string(fallback) : out;
}

std::string shown(const std::string& name) {
  return "\"" + escape_control_characters(name) + "\"";
}

// A changed name that equals another (case ignored) gets "_2", "_3"... within `max_length`.
void make_changed_unique(const std::vector<std::string>& names, std::vector<std::string>& fixed,
                         size_t max_length) {
  std::set<std::string> taken;
  for (size_t i = 0; i < names.size(); ++i)
    if (fixed[i] == names[i]) taken.insert(to_lower_ascii(fixed[i]));
  for (size_t i = 0; i < names.size(); ++i) {
    if (fixed[i] == names[i]) continue;
    const std::string base = fixed[i];
    for (int n = 2; taken.count(to_lower_ascii(fixed[i])); ++n) {
      const std::string suffix = "_" + std::to_string(n);
      fixed[i] = base.substr(0, std::min(base.size(), max_length - suffix.size())) + suffix;
    }
    taken.insert(to_lower_ascii(fixed[i]));
  }
}

// Renames `names` where needed; reports each change as `what` "old" -> "new". `all_unique`:
// equal names (case ignored) are an error for the compiler (bones), so they change too;
// otherwise only a changed name must not meet another.
void make_carried(std::vector<std::string>& names, size_t max_length, std::string_view fallback,
                  const std::string& what, std::vector<std::string>& renames, bool all_unique) {
  std::vector<std::string> fixed;
  for (const std::string& name : names) fixed.push_back(carried(name, max_length, fallback));
  if (all_unique)
    make_names_unique(fixed, max_length);
  else
    make_changed_unique(names, fixed, max_length);
  for (size_t i = 0; i < names.size(); ++i)
    if (fixed[i] != names[i]) {
      renames.push_back("renamed " + what + " " + shown(names[i]) + " to " + shown(fixed[i]) +
                        " (the compiler would refuse it)");
      names[i] = fixed[i];
    }
}

void rename_bones(Scene& scene, std::vector<std::string>& renames) {
  std::vector<std::string> names;
  for (const Bone& bone : scene.bones) names.push_back(bone.name);
  make_carried(names, kMaxShort, "bone", "bone", renames, true);
  std::map<std::string, std::string> renamed; // lower-case old name -> new name
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] != scene.bones[i].name) renamed[to_lower_ascii(scene.bones[i].name)] = names[i];
    scene.bones[i].name = names[i];
  }
  if (renamed.empty()) return;
  auto follow = [&](std::string& bone) {
    auto found = renamed.find(to_lower_ascii(bone));
    if (found != renamed.end()) bone = found->second;
  };
  GameData& game = scene.game;
  for (Controller& c : game.controllers) follow(c.bone);
  for (Attachment& a : game.attachments) follow(a.bone);
  for (Hitbox& h : game.hitboxes) follow(h.bone);
  for (HitGroup& h : game.hit_groups) follow(h.bone);
  for (std::string& bone : game.mirror_bones) follow(bone);
  follow(game.root_bone);
}

void rename_sequences(Scene& scene, std::vector<std::string>& renames) {
  std::vector<std::string> names;
  for (const Sequence& seq : scene.game.sequences) names.push_back(seq.name);
  make_carried(names, kMaxShort, "sequence", "sequence", renames, false);
  for (size_t s = 0; s < names.size(); ++s) {
    Sequence& seq = scene.game.sequences[s];
    seq.name = names[s];
    // An animation without a name would get no SMD: it takes its sequence's.
    for (size_t b = 0; b < seq.blends.size(); ++b) {
      const int blend = seq.blends[b];
      if (blend < 0 || size_t(blend) >= scene.animations.size()) continue;
      std::string& animation = scene.animations[size_t(blend)].name;
      if (carried(animation, kMaxLong, "").empty())
        animation = seq.name + (b == 0 ? "" : "_blend" + std::to_string(b + 1));
    }
  }
}

// Texture names keep their extension (`.bmp`) when cut to the field.
void rename_textures(Scene& scene, std::vector<std::string>& renames) {
  std::vector<std::string> stems, extensions;
  for (const Material& material : scene.materials) {
    const std::string& name = material.name;
    const size_t dot = name.rfind('.');
    const bool bmp = dot != std::string::npos && equals_ignore_case(name.substr(dot), ".bmp");
    stems.push_back(bmp ? name.substr(0, dot) : name);
    extensions.push_back(bmp ? name.substr(dot) : "");
  }
  std::vector<std::string> before = stems;
  make_carried(stems, kMaxLong - 4, "texture", "texture", renames, false);
  for (size_t m = 0; m < stems.size(); ++m)
    if (stems[m] != before[m]) scene.materials[m].name = stems[m] + ".bmp";
}

} // namespace

std::vector<std::string> make_names_compilable(Scene& scene) {
  std::vector<std::string> renames;
  rename_bones(scene, renames);
  rename_sequences(scene, renames);
  rename_textures(scene, renames);
  return renames;
}

} // namespace gb::qcw
