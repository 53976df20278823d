// compiled::Model -> bytes of name.mdl, nameT.mdl and nameNN.mdl, in the layout of
// mdl-v10.md §14: every struct zeroed before it is filled, every block 4-byte aligned, header
// `length` exact, pixel data last, sound fields and every field Valve leaves unset at 0.
#include "core/engine_limits.h"
#include "core/error.h"
#include "exporters/mdl/anim_offsets.h"
#include "exporters/mdl/mdl_compiler.h"
#include "exporters/mdl/serialize_writer.h"

#include <algorithm>

namespace gb {
namespace serialize {

void copy_name(char* field, size_t field_size, const std::string& name, const std::string& what,
               const std::string& file) {
  if (name.size() + 1 > field_size)
    fail_in_file(file, what + " '" + name + "' is " + std::to_string(name.size()) +
                           " bytes long, the limit is " + std::to_string(field_size - 1) +
                           "; shorten it");
  std::memset(field, 0, field_size);
  std::memcpy(field, name.data(), name.size());
}

int32_t write_animation_block(ByteWriter& out, const compiled::Sequence& sequence,
                              size_t bone_count, const std::string& file) {
  const int32_t index = out.offset();
  const size_t entries_at = out.reserve(sequence.blends.size() * bone_count * sizeof(mdl::Anim));
  out.align4();
  for (size_t b = 0; b < sequence.blends.size(); ++b)
    if (sequence.blends[b].size() != bone_count)
      fail_in_file(file, "sequence '" + sequence.name + "' blend " + std::to_string(b) + " has " +
                             std::to_string(sequence.blends[b].size()) + " bones, the model " +
                             std::to_string(bone_count));
  std::vector<mdl::Anim> entries(sequence.blends.size() * bone_count, zeroed<mdl::Anim>());
  for (const compile::StreamSlot& slot : compile::channel_stream_order(sequence, bone_count)) {
    const size_t entry = slot.blend * bone_count + slot.bone;
    const size_t distance = out.size() - (entries_at + entry * sizeof(mdl::Anim));
    if (distance > compile::kMaxChannelOffset)
      fail_in_file(file, "sequence '" + sequence.name + "': the animation of bone " +
                             std::to_string(slot.bone) + " starts " + std::to_string(distance) +
                             " bytes after its entry, more than 65535; shorten the "
                             "sequence or split it");
    entries[entry].offset[slot.channel] = uint16_t(distance);
    const std::vector<uint16_t>& stream =
        sequence.blends[slot.blend][slot.bone].channels[size_t(slot.channel)];
    out.append_bytes(stream.data(), stream.size() * sizeof(uint16_t));
  }
  for (size_t entry = 0; entry < entries.size(); ++entry)
    out.put_at(entries_at + entry * sizeof(mdl::Anim), entries[entry]);
  out.align4();
  return index;
}

} // namespace serialize

namespace {

using serialize::ByteWriter;
using serialize::copy_name;
using serialize::vec3;
using serialize::zeroed;

std::vector<compiled::SequenceGroup> groups_of(const compiled::Model& model) {
  if (!model.sequence_groups.empty()) return model.sequence_groups;
  return {compiled::SequenceGroup{"default", ""}};
}

void check_groups(const compiled::Model& model, size_t group_count) {
  if (group_count > size_t(kGoldsrcLimits.sequence_groups))
    fail_in_file(model.name, std::to_string(group_count) +
                                 " sequence groups, engines load at most " +
                                 std::to_string(kGoldsrcLimits.sequence_groups));
  for (const compiled::Sequence& seq : model.sequences)
    if (seq.group < 0 || size_t(seq.group) >= group_count)
      fail_in_file(model.name, "sequence '" + seq.name + "' is in group " +
                                   std::to_string(seq.group) + " of " +
                                   std::to_string(group_count));
}

void write_bones(ByteWriter& out, const compiled::Model& model, mdl::Header& h) {
  h.numbones = int32_t(model.bones.size());
  h.boneindex = out.offset();
  for (const compiled::Bone& bone : model.bones) {
    auto r = zeroed<mdl::Bone>();
    copy_name(r.name, sizeof r.name, bone.name, "bone name", model.name);
    r.parent = bone.parent;
    for (int c = 0; c < 6; ++c) {
      r.bonecontroller[c] = bone.controller[size_t(c)];
      r.value[c] = bone.value[size_t(c)];
      r.scale[c] = bone.scale[size_t(c)];
    }
    out.append(r);
  }
  out.align4();
}

void write_links(ByteWriter& out, const compiled::Model& model, mdl::Header& h) {
  h.numbonecontrollers = int32_t(model.controllers.size());
  h.bonecontrollerindex = out.offset();
  for (const compiled::Controller& c : model.controllers) {
    auto r = zeroed<mdl::BoneController>();
    r.bone = c.bone;
    r.type = int32_t(c.type);
    r.start = c.start;
    r.end = c.end;
    r.index = c.index;
    out.append(r);
  }
  out.align4();
  h.numattachments = int32_t(model.attachments.size());
  h.attachmentindex = out.offset();
  for (const compiled::Attachment& a : model.attachments) {
    auto r = zeroed<mdl::Attachment>();
    copy_name(r.name, sizeof r.name, a.name, "attachment name", model.name);
    r.bone = a.bone;
    r.org = vec3(a.origin);
    out.append(r);
  }
  out.align4();
  h.numhitboxes = int32_t(model.hitboxes.size());
  h.hitboxindex = out.offset();
  for (const compiled::Hitbox& box : model.hitboxes) {
    auto r = zeroed<mdl::Hitbox>();
    r.bone = box.bone;
    r.group = box.group;
    r.bbmin = vec3(box.min);
    r.bbmax = vec3(box.max);
    out.append(r);
  }
  out.align4();
}

mdl::SequenceDesc describe(const compiled::Sequence& seq, int32_t animindex,
                           const std::string& file) {
  auto d = zeroed<mdl::SequenceDesc>();
  copy_name(d.label, sizeof d.label, seq.name, "sequence name", file);
  d.fps = seq.fps;
  d.flags = seq.flags;
  d.activity = seq.activity;
  d.actweight = seq.activity_weight;
  d.numevents = int32_t(seq.events.size());
  d.numframes = seq.frame_count;
  d.numpivots = int32_t(seq.pivots.size());
  d.motiontype = int32_t(seq.motion_type);
  d.motionbone = seq.motion_bone;
  d.linearmovement = vec3(seq.linear_movement);
  d.bbmin = vec3(seq.bbmin);
  d.bbmax = vec3(seq.bbmax);
  d.numblends = int32_t(seq.blends.size());
  d.animindex = animindex;
  for (int i = 0; i < 2; ++i) {
    d.blendtype[i] = seq.blend_type[size_t(i)];
    d.blendstart[i] = seq.blend_start[size_t(i)];
    d.blendend[i] = seq.blend_end[size_t(i)];
  }
  d.seqgroup = seq.group;
  d.entrynode = seq.entry_node;
  d.exitnode = seq.exit_node;
  d.nodeflags = seq.node_flags;
  return d;
}

void write_sequences(ByteWriter& out, const compiled::Model& model,
                     const std::vector<int32_t>& animindex, mdl::Header& h) {
  h.numseq = int32_t(model.sequences.size());
  h.seqindex = out.offset();
  const size_t at = out.reserve(model.sequences.size() * sizeof(mdl::SequenceDesc));
  out.align4();
  for (size_t i = 0; i < model.sequences.size(); ++i) {
    const compiled::Sequence& seq = model.sequences[i];
    mdl::SequenceDesc d = describe(seq, animindex[i], model.name);
    d.eventindex = out.offset();
    for (const compiled::Event& e : seq.events) {
      auto r = zeroed<mdl::Event>();
      r.frame = e.frame;
      r.event = e.event;
      copy_name(r.options, sizeof r.options, e.options, "event option", model.name);
      out.append(r);
    }
    out.align4();
    d.pivotindex = out.offset();
    for (const compiled::Pivot& p : seq.pivots) {
      auto r = zeroed<mdl::Pivot>();
      r.org = vec3(p.origin);
      r.start = p.start;
      r.end = p.end;
      out.append(r);
    }
    out.align4();
    out.put_at(at + i * sizeof(mdl::SequenceDesc), d);
  }
}

void write_groups_and_transitions(ByteWriter& out, const compiled::Model& model,
                                  const std::vector<compiled::SequenceGroup>& groups,
                                  mdl::Header& h) {
  h.numseqgroups = int32_t(groups.size());
  h.seqgroupindex = out.offset();
  for (const compiled::SequenceGroup& g : groups) {
    auto r = zeroed<mdl::SequenceGroup>();
    copy_name(r.label, sizeof r.label, g.label, "sequence group label", model.name);
    copy_name(r.name, sizeof r.name, g.name, "sequence group file name", model.name);
    out.append(r);
  }
  out.align4();
  const size_t n = size_t(std::max(0, model.transition_nodes));
  if (model.transitions.size() != n * n)
    fail_in_file(model.name, "the transition table has " +
                                 std::to_string(model.transitions.size()) + " entries for " +
                                 std::to_string(n) + " nodes");
  h.numtransitions = int32_t(n);
  h.transitionindex = out.offset();
  out.append_bytes(model.transitions.data(), model.transitions.size());
  out.align4();
}

mdl::Header new_header(int32_t ident) {
  auto h = zeroed<mdl::Header>();
  h.id = ident;
  h.version = mdl::kVersion;
  return h;
}

std::string write_main_file(const compiled::Model& model,
                            const std::vector<compiled::SequenceGroup>& groups,
                            std::vector<int32_t> animindex) {
  ByteWriter out;
  mdl::Header h = new_header(mdl::kIdentStudio);
  copy_name(h.name, sizeof h.name, model.name, "model name", model.name);
  h.eyeposition = vec3(model.eye_position);
  h.min = vec3(model.min);
  h.max = vec3(model.max);
  h.bbmin = vec3(model.bbmin);
  h.bbmax = vec3(model.bbmax);
  h.flags = model.flags;
  out.reserve(sizeof h);
  out.align4();
  write_bones(out, model, h);
  write_links(out, model, h);
  for (size_t i = 0; i < model.sequences.size(); ++i)
    if (model.sequences[i].group == 0)
      animindex[i] =
          serialize::write_animation_block(out, model.sequences[i], model.bones.size(), model.name);
  write_sequences(out, model, animindex, h);
  write_groups_and_transitions(out, model, groups, h);
  serialize::write_body_parts(out, model, h, model.name);
  if (!model.external_textures) serialize::write_textures(out, model, h, model.name);
  h.length = out.offset();
  out.put_at(0, h);
  return out.take();
}

std::string write_group_file(const compiled::Model& model, const compiled::SequenceGroup& group,
                             int index, std::vector<int32_t>& animindex) {
  ByteWriter out;
  auto h = zeroed<mdl::SequenceHeader>();
  h.id = mdl::kIdentSequence;
  h.version = mdl::kVersion;
  copy_name(h.name, sizeof h.name, group.name, "sequence group file name", model.name);
  out.reserve(sizeof h);
  out.align4();
  for (size_t i = 0; i < model.sequences.size(); ++i)
    if (model.sequences[i].group == index)
      animindex[i] =
          serialize::write_animation_block(out, model.sequences[i], model.bones.size(), model.name);
  h.length = out.offset();
  out.put_at(0, h);
  return out.take();
}

std::string write_texture_file(const compiled::Model& model) {
  ByteWriter out;
  mdl::Header h = new_header(mdl::kIdentStudio); // name empty, no bones: a texture-only file
  out.reserve(sizeof h);
  out.align4();
  serialize::write_textures(out, model, h, model.name);
  h.length = out.offset();
  out.put_at(0, h);
  return out.take();
}

} // namespace

static MdlFiles serialize_files(const compiled::Model& model) {
  const std::vector<compiled::SequenceGroup> groups = groups_of(model);
  check_groups(model, groups.size());
  std::vector<int32_t> animindex(model.sequences.size(), 0);
  MdlFiles files;
  // Group files first: their animindex values go into the main file's descriptors.
  for (size_t g = 1; g < groups.size(); ++g)
    files.groups.push_back(write_group_file(model, groups[g], int(g), animindex));
  if (model.external_textures) files.textures = write_texture_file(model);
  files.main = write_main_file(model, groups, std::move(animindex));
  return files;
}

MdlFiles serialize_model(const compiled::Model& model, const std::string& source_name) {
  // The steps name the model by its header name (the output's, `rel.mdl` for `rel.gltf`).
  try {
    return serialize_files(model);
  } catch (const Error& e) {
    if (source_name.empty() || e.where().file != model.name) throw;
    SourcePosition where = e.where();
    where.file = source_name;
    throw Error(where, e.detail());
  }
}

} // namespace gb
