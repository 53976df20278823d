// Bones, bone controllers, hitboxes and attachments (mdl-v10.md §3, §4, §5, §10).
#include "importers/mdl/mdl_parts.h"

namespace gb::mdl_read {

namespace {

glm::vec3 vec(const mdl::Vec3& v) {
  return glm::vec3(v.x, v.y, v.z);
}

std::string at_index(const char* what, size_t i) {
  return std::string(what) + " " + std::to_string(i);
}

// Fails unless `bone` names one of the model's bones.
void check_bone(const Bytes& file, int64_t at, const std::string& owner, int bone, size_t bones) {
  if (bone < 0 || size_t(bone) >= bones)
    file.fail(at, owner + ": bone " + std::to_string(bone) + " does not exist (" +
                      std::to_string(bones) + " bones)");
}

void read_bones(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t n = file.count(h.numbones, GB_HEADER_FIELD(numbones), sizeof(mdl::Bone));
  const auto raw = file.read_array<mdl::Bone>(h.boneindex, n, GB_HEADER_FIELD(boneindex));
  for (size_t i = 0; i < raw.size(); ++i) {
    const mdl::Bone& r = raw[i];
    const int64_t at = h.boneindex + int64_t(i) * int64_t(sizeof(mdl::Bone));
    compiled::Bone bone;
    bone.name = fixed_name(r.name);
    // Parents must precede children: this also rules out every cycle.
    if (r.parent < -1 || r.parent >= int64_t(i))
      file.fail(at + int64_t(offsetof(mdl::Bone, parent)),
                at_index("bone", i) + " '" + bone.name + "': parent " + std::to_string(r.parent) +
                    " does not precede it (parents come first; a cycle or forward reference)");
    bone.parent = r.parent;
    file.check_finite(at + int64_t(offsetof(mdl::Bone, value)), r.value,
                      at_index("bone", i) + " value");
    file.check_finite(at + int64_t(offsetof(mdl::Bone, scale)), r.scale,
                      at_index("bone", i) + " scale");
    for (size_t c = 0; c < 6; ++c) {
      const int32_t ctl = r.bonecontroller[c];
      if (ctl < -1 || ctl >= h.numbonecontrollers)
        file.fail(at + int64_t(offsetof(mdl::Bone, bonecontroller) + 4 * c),
                  at_index("bone", i) + " '" + bone.name + "': controller " + std::to_string(ctl) +
                      " does not exist (" + std::to_string(h.numbonecontrollers) + " controllers)");
      bone.controller[c] = ctl;
      bone.value[c] = r.value[c];
      bone.scale[c] = r.scale[c];
    }
    model.bones.push_back(std::move(bone));
  }
}

void read_controllers(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t n = file.count(h.numbonecontrollers, GB_HEADER_FIELD(numbonecontrollers),
                               sizeof(mdl::BoneController));
  const auto raw = file.read_array<mdl::BoneController>(h.bonecontrollerindex, n,
                                                        GB_HEADER_FIELD(bonecontrollerindex));
  for (size_t i = 0; i < raw.size(); ++i) {
    const int64_t at = h.bonecontrollerindex + int64_t(i * sizeof(mdl::BoneController));
    check_bone(file, at, at_index("bone controller", i), raw[i].bone, model.bones.size());
    model.controllers.push_back(compiled::Controller{raw[i].bone, uint32_t(raw[i].type),
                                                     raw[i].start, raw[i].end, raw[i].index});
  }
}

void read_hitboxes(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t n = file.count(h.numhitboxes, GB_HEADER_FIELD(numhitboxes), sizeof(mdl::Hitbox));
  const auto raw = file.read_array<mdl::Hitbox>(h.hitboxindex, n, GB_HEADER_FIELD(hitboxindex));
  for (size_t i = 0; i < raw.size(); ++i) {
    const int64_t at = h.hitboxindex + int64_t(i * sizeof(mdl::Hitbox));
    check_bone(file, at, at_index("hitbox", i), raw[i].bone, model.bones.size());
    check_finite(file, at + int64_t(offsetof(mdl::Hitbox, bbmin)), raw[i].bbmin,
                 at_index("hitbox", i) + " bbmin");
    check_finite(file, at + int64_t(offsetof(mdl::Hitbox, bbmax)), raw[i].bbmax,
                 at_index("hitbox", i) + " bbmax");
    model.hitboxes.push_back(
        compiled::Hitbox{raw[i].bone, raw[i].group, vec(raw[i].bbmin), vec(raw[i].bbmax)});
  }
}

void read_attachments(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t n =
      file.count(h.numattachments, GB_HEADER_FIELD(numattachments), sizeof(mdl::Attachment));
  const auto raw =
      file.read_array<mdl::Attachment>(h.attachmentindex, n, GB_HEADER_FIELD(attachmentindex));
  for (size_t i = 0; i < raw.size(); ++i) {
    const int64_t at = h.attachmentindex + int64_t(i * sizeof(mdl::Attachment));
    check_bone(file, at + int64_t(offsetof(mdl::Attachment, bone)), at_index("attachment", i),
               raw[i].bone, model.bones.size());
    check_finite(file, at + int64_t(offsetof(mdl::Attachment, org)), raw[i].org,
                 at_index("attachment", i) + " org");
    model.attachments.push_back(
        compiled::Attachment{fixed_name(raw[i].name), raw[i].bone, vec(raw[i].org)});
  }
}

} // namespace

void read_skeleton(const Bytes& file, const mdl::Header& header, compiled::Model& model) {
  read_bones(file, header, model);
  read_controllers(file, header, model);
  read_hitboxes(file, header, model);
  read_attachments(file, header, model);
}

} // namespace gb::mdl_read
