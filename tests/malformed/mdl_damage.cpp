#include "tests/malformed/mdl_damage.h"

#include "formats/mdl/mdl_layout.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace gb::test {

namespace {

using mdl::Header;

struct HeaderField {
  const char* name;
  size_t at;
};
#define GB_FIELD(name)                                                                             \
  HeaderField {                                                                                    \
#name, offsetof(Header, name)                                                                  \
  }

// Every section offset of the header, and every count with the offset it goes with.
constexpr HeaderField kOffsets[] = {
    GB_FIELD(boneindex),        GB_FIELD(bonecontrollerindex), GB_FIELD(hitboxindex),
    GB_FIELD(seqindex),         GB_FIELD(seqgroupindex),       GB_FIELD(textureindex),
    GB_FIELD(texturedataindex), GB_FIELD(skinindex),           GB_FIELD(bodypartindex),
    GB_FIELD(attachmentindex),  GB_FIELD(transitionindex)};
struct CountField {
  HeaderField count;
  HeaderField offset;
};
constexpr CountField kCounts[] = {{GB_FIELD(numbones), GB_FIELD(boneindex)},
                                  {GB_FIELD(numbonecontrollers), GB_FIELD(bonecontrollerindex)},
                                  {GB_FIELD(numhitboxes), GB_FIELD(hitboxindex)},
                                  {GB_FIELD(numseq), GB_FIELD(seqindex)},
                                  {GB_FIELD(numseqgroups), GB_FIELD(seqgroupindex)},
                                  {GB_FIELD(numtextures), GB_FIELD(textureindex)},
                                  {GB_FIELD(numskinref), GB_FIELD(skinindex)},
                                  {GB_FIELD(numskinfamilies), GB_FIELD(skinindex)},
                                  {GB_FIELD(numbodyparts), GB_FIELD(bodypartindex)},
                                  {GB_FIELD(numattachments), GB_FIELD(attachmentindex)},
                                  {GB_FIELD(numtransitions), GB_FIELD(transitionindex)}};
#undef GB_FIELD

int32_t get32(const std::string& bytes, size_t at) {
  int32_t value;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

// The texture counts of a model whose textures are in nameT.mdl (textureindex 0) are never
// read, like an offset whose count is 0.
bool is_read(const std::string& mdl, const CountField& c) {
  const bool texture_field =
      c.offset.at == offsetof(Header, textureindex) || c.offset.at == offsetof(Header, skinindex);
  return !texture_field || get32(mdl, offsetof(Header, textureindex)) != 0;
}
template <class T> std::string with(std::string bytes, size_t at, T value) {
  std::memcpy(bytes.data() + at, &value, sizeof(T));
  return bytes;
}

} // namespace

std::vector<DamagedFile> truncated_at_sections(const std::string& mdl) {
  std::vector<DamagedFile> out;
  out.push_back({"trunc_empty", ""});
  out.push_back({"trunc_ident", mdl.substr(0, 4)});
  out.push_back({"trunc_in_header", mdl.substr(0, sizeof(Header) - 1)});
  for (const HeaderField& f : kOffsets) {
    const int32_t at = get32(mdl, f.at);
    if (at <= int32_t(sizeof(Header)) || size_t(at) >= mdl.size()) continue;
    const std::string cut = mdl.substr(0, size_t(at));
    // As cut, the length field already disagrees; with it corrected, the section's own
    // bounds checks must catch it.
    out.push_back({std::string("trunc_") + f.name, cut});
    out.push_back({std::string("trunc_len_") + f.name,
                   with(cut, offsetof(Header, length), int32_t(cut.size()))});
  }
  return out;
}

std::vector<DamagedFile> counts_times_1000(const std::string& mdl) {
  std::vector<DamagedFile> out;
  for (const CountField& c : kCounts) {
    if (!is_read(mdl, c)) continue;
    const int32_t count = get32(mdl, c.count.at);
    out.push_back({std::string("x1000_") + c.count.name,
                   with(mdl, c.count.at, int32_t(count == 0 ? 1000 : count * 1000))});
  }
  return out;
}

std::vector<DamagedFile> offsets_past_end(const std::string& mdl) {
  std::vector<DamagedFile> out;
  for (const CountField& c : kCounts) {
    if (get32(mdl, c.count.at) == 0) continue; // an unused offset is never read
    out.push_back({std::string("past_end_") + c.offset.name + "_" + c.count.name,
                   with(mdl, c.offset.at, int32_t(mdl.size() + 16))});
    out.push_back({std::string("max_") + c.offset.name + "_" + c.count.name,
                   with(mdl, c.offset.at, std::numeric_limits<int32_t>::max())});
  }
  return out;
}

std::vector<DamagedFile> negative_sizes(const std::string& mdl) {
  std::vector<DamagedFile> out;
  out.push_back({"negative_length", with(mdl, offsetof(Header, length), int32_t(-1))});
  for (const CountField& c : kCounts) {
    if (!is_read(mdl, c)) continue;
    out.push_back({std::string("negative_") + c.count.name, with(mdl, c.count.at, int32_t(-1))});
    if (get32(mdl, c.count.at) != 0)
      out.push_back({std::string("negative_") + c.offset.name + "_" + c.count.name,
                     with(mdl, c.offset.at, int32_t(-64))});
  }
  // The first texture's width and height.
  const int32_t texture = get32(mdl, offsetof(Header, textureindex));
  if (get32(mdl, offsetof(Header, numtextures)) > 0) {
    out.push_back({"negative_texture_width",
                   with(mdl, size_t(texture) + offsetof(mdl::Texture, width), int32_t(-4))});
    out.push_back({"negative_texture_height",
                   with(mdl, size_t(texture) + offsetof(mdl::Texture, height), int32_t(-4))});
  }
  return out;
}

std::vector<DamagedFile> non_finite_floats(const std::string& mdl) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const size_t bone = size_t(get32(mdl, offsetof(Header, boneindex)));
  const size_t seq = size_t(get32(mdl, offsetof(Header, seqindex)));
  std::vector<DamagedFile> out;
  out.push_back({"nan_eyeposition", with(mdl, offsetof(Header, eyeposition), nan)});
  out.push_back({"inf_bbmax", with(mdl, offsetof(Header, bbmax) + 8, -inf)});
  out.push_back({"nan_bone_value", with(mdl, bone + offsetof(mdl::Bone, value), nan)});
  out.push_back({"inf_bone_scale", with(mdl, bone + offsetof(mdl::Bone, scale) + 12, inf)});
  out.push_back({"nan_sequence_fps", with(mdl, seq + offsetof(mdl::SequenceDesc, fps), nan)});
  out.push_back(
      {"inf_sequence_movement", with(mdl, seq + offsetof(mdl::SequenceDesc, linearmovement), inf)});
  // The first vertex of the first model of the first body part.
  const size_t part = size_t(get32(mdl, offsetof(Header, bodypartindex)));
  const size_t model = size_t(get32(mdl, part + offsetof(mdl::BodyPart, modelindex)));
  const size_t vertex = size_t(get32(mdl, model + offsetof(mdl::Model, vertindex)));
  out.push_back({"nan_vertex", with(mdl, vertex + 4, nan)});
  return out;
}

std::vector<DamagedFile> bone_parent_cycles(const std::string& mdl) {
  const size_t bone = size_t(get32(mdl, offsetof(Header, boneindex)));
  const size_t parent = offsetof(mdl::Bone, parent);
  const size_t second = bone + sizeof(mdl::Bone);
  std::vector<DamagedFile> out;
  out.push_back(
      {"parent_cycle", with(with(mdl, bone + parent, int32_t(1)), second + parent, int32_t(0))});
  out.push_back({"parent_self", with(mdl, second + parent, int32_t(1))});
  out.push_back({"parent_missing", with(mdl, second + parent, int32_t(77))});
  out.push_back({"parent_negative", with(mdl, second + parent, int32_t(-5))});
  return out;
}

} // namespace gb::test
