// Sequence descriptors with events, pivots and animation streams, sequence groups and the
// transition table (mdl-v10.md §6-§9, §13).
#include "importers/mdl/mdl_parts.h"

#include "core/engine_limits.h"
#include "formats/mdl/anim_decode.h"

namespace gb::mdl_read {

namespace {

// Beyond Valve's 2048 frames, but small enough that posing every frame stays bounded.
constexpr int kMaxReaderFrames = 65536;

glm::vec3 vec(const mdl::Vec3& v) {
  return glm::vec3(v.x, v.y, v.z);
}

#define GB_SEQ_FIELD(name)                                                                         \
  Field {                                                                                          \
    "sequence " + label + " " #name, at + int64_t(offsetof(mdl::SequenceDesc, name))               \
  }

void read_events_and_pivots(const Bytes& file, const mdl::SequenceDesc& d, const std::string& label,
                            int64_t at, compiled::Sequence& seq) {
  const int64_t n = file.count(d.numevents, GB_SEQ_FIELD(numevents), sizeof(mdl::Event));
  for (const mdl::Event& e : file.read_array<mdl::Event>(d.eventindex, n, GB_SEQ_FIELD(eventindex)))
    seq.events.push_back(compiled::Event{e.frame, e.event, fixed_name(e.options)});
  const int64_t np = file.count(d.numpivots, GB_SEQ_FIELD(numpivots), sizeof(mdl::Pivot));
  for (const mdl::Pivot& p :
       file.read_array<mdl::Pivot>(d.pivotindex, np, GB_SEQ_FIELD(pivotindex)))
    seq.pivots.push_back(compiled::Pivot{vec(p.org), p.start, p.end});
}

// Names a channel in messages: built only when one of its checks fails.
std::string channel_name(const std::string& label, size_t blend, size_t bone, int channel) {
  return "sequence " + label + " blend " + std::to_string(blend) + " bone " + std::to_string(bone) +
         " channel " + std::to_string(channel);
}

// One channel's stream, copied out as far as the engine's walk over the sequence's frames
// reaches (complete blocks), bounded by the end of the file. The stream is walked where it
// lies in the file; the checked calls in the error branches fail with the channel's name, so
// the common path builds no text.
std::vector<uint16_t> read_stream(const Bytes& file, int64_t entry_at, int channel, uint16_t offset,
                                  int frames, const std::string& label, size_t blend, size_t bone) {
  const int64_t start = entry_at + offset;
  const std::string_view bytes = file.bytes_from(start);
  if (bytes.size() < 2) // not even one item there
    file.check_range(
        start, 1, 2,
        Field{channel_name(label, blend, bone, channel) + " offset", entry_at + 2 * channel});
  std::vector<uint16_t> items;
  if (const std::optional<size_t> used = mdl::try_channel_items_used(bytes, frames)) {
    items.resize(*used);
    std::memcpy(items.data(), bytes.data(), *used * 2);
    return items;
  }
  items.resize(bytes.size() / 2); // the whole rest of the file, for the message
  std::memcpy(items.data(), bytes.data(), items.size() * 2);
  mdl::channel_items_used(
      items, frames,
      mdl::StreamOrigin{file.file(), start, channel_name(label, blend, bone, channel)});
  return items; // not reached: the stream was found short
}

void read_animations(const Bytes& file, const mdl::SequenceDesc& d, const std::string& label,
                     int64_t at, size_t bones, compiled::Sequence& seq) {
  const int64_t entries = int64_t(d.numblends) * int64_t(bones);
  const auto anims = file.read_array<mdl::Anim>(d.animindex, entries, GB_SEQ_FIELD(animindex));
  seq.blends.assign(size_t(d.numblends), std::vector<compiled::BoneAnimation>(bones));
  for (size_t b = 0; b < size_t(d.numblends); ++b)
    for (size_t bone = 0; bone < bones; ++bone) {
      const size_t e = b * bones + bone;
      const int64_t entry_at = d.animindex + int64_t(e * sizeof(mdl::Anim));
      for (int c = 0; c < 6; ++c) {
        if (anims[e].offset[c] == 0) continue; // constant: the bone default
        seq.blends[b][bone].channels[size_t(c)] =
            read_stream(file, entry_at, c, anims[e].offset[c], seq.frame_count, label, b, bone);
      }
    }
}

const Bytes& group_file(const Bytes& main, const std::vector<const Bytes*>& groups, int group,
                        const Field& field, const std::string& label) {
  if (group == 0) return main;
  if (size_t(group) >= groups.size() || groups[size_t(group)] == nullptr)
    main.fail(field.at, "sequence " + label + " is in sequence group " + std::to_string(group) +
                            ", whose file (<model>" + (group < 10 ? "0" : "") +
                            std::to_string(group) + ".mdl) was not found");
  return *groups[size_t(group)];
}

compiled::Sequence read_sequence(const Bytes& file, const mdl::Header& h, size_t index,
                                 const std::vector<const Bytes*>& groups, size_t bones) {
  const int64_t at = h.seqindex + int64_t(index * sizeof(mdl::SequenceDesc));
  const auto d = file.read<mdl::SequenceDesc>(at, GB_HEADER_FIELD(seqindex));
  compiled::Sequence seq;
  seq.name = fixed_name(d.label);
  const std::string label = std::to_string(index) + " '" + seq.name + "'";
  const float fps[1] = {d.fps};
  file.check_finite(GB_SEQ_FIELD(fps).at, fps, "sequence " + label + " fps");
  check_finite(file, GB_SEQ_FIELD(linearmovement).at, d.linearmovement,
               "sequence " + label + " linearmovement");
  seq.fps = d.fps;
  seq.flags = d.flags;
  seq.activity = d.activity;
  seq.activity_weight = d.actweight;
  read_events_and_pivots(file, d, label, at, seq);
  if (d.numframes < 1 || d.numframes > kMaxReaderFrames)
    file.fail(GB_SEQ_FIELD(numframes).at, "sequence " + label + ": numframes " +
                                              std::to_string(d.numframes) + " is not in 1.." +
                                              std::to_string(kMaxReaderFrames));
  seq.frame_count = d.numframes;
  seq.motion_type = uint32_t(d.motiontype);
  seq.motion_bone = d.motionbone;
  seq.linear_movement = vec(d.linearmovement);
  seq.bbmin = vec(d.bbmin);
  seq.bbmax = vec(d.bbmax);
  for (size_t a = 0; a < 2; ++a) {
    seq.blend_type[a] = d.blendtype[a];
    seq.blend_start[a] = d.blendstart[a];
    seq.blend_end[a] = d.blendend[a];
  }
  if (d.numblends < 1 || d.numblends > kGoldsrcLimits.blends)
    file.fail(GB_SEQ_FIELD(numblends).at, "sequence " + label + ": numblends " +
                                              std::to_string(d.numblends) + " is not in 1.." +
                                              std::to_string(kGoldsrcLimits.blends));
  if (d.seqgroup < 0 || d.seqgroup >= h.numseqgroups)
    file.fail(GB_SEQ_FIELD(seqgroup).at, "sequence " + label + ": seqgroup " +
                                             std::to_string(d.seqgroup) + " does not exist (" +
                                             std::to_string(h.numseqgroups) + " groups)");
  seq.group = d.seqgroup;
  seq.entry_node = d.entrynode;
  seq.exit_node = d.exitnode;
  seq.node_flags = d.nodeflags;
  const Bytes& anim_file = group_file(file, groups, d.seqgroup, GB_SEQ_FIELD(seqgroup), label);
  read_animations(anim_file, d, label, at, bones, seq);
  return seq;
}

void read_groups_and_transitions(const Bytes& file, const mdl::Header& h, compiled::Model& model) {
  const int64_t n =
      file.count(h.numseqgroups, GB_HEADER_FIELD(numseqgroups), sizeof(mdl::SequenceGroup));
  for (const mdl::SequenceGroup& g :
       file.read_array<mdl::SequenceGroup>(h.seqgroupindex, n, GB_HEADER_FIELD(seqgroupindex)))
    model.sequence_groups.push_back(
        compiled::SequenceGroup{fixed_name(g.label), fixed_name(g.name)});
  const int64_t nodes = file.count(h.numtransitions, GB_HEADER_FIELD(numtransitions), 1);
  if (nodes > 0 && nodes * nodes > file.size())
    file.fail(GB_HEADER_FIELD(numtransitions).at,
              "numtransitions = " + std::to_string(nodes) + ": a " + std::to_string(nodes) + " x " +
                  std::to_string(nodes) + " table cannot fit in the file");
  model.transition_nodes = int(nodes);
  model.transitions =
      file.read_array<uint8_t>(h.transitionindex, nodes * nodes, GB_HEADER_FIELD(transitionindex));
}

} // namespace

void read_sequences(const Bytes& file, const mdl::Header& header,
                    const std::vector<const Bytes*>& group_files, compiled::Model& model) {
  read_groups_and_transitions(file, header, model);
  const int64_t n = file.count(header.numseq, GB_HEADER_FIELD(numseq), sizeof(mdl::SequenceDesc));
  file.check_range(header.seqindex, n, sizeof(mdl::SequenceDesc), GB_HEADER_FIELD(seqindex));
  for (size_t i = 0; i < size_t(n); ++i)
    model.sequences.push_back(read_sequence(file, header, i, group_files, model.bones.size()));
}

} // namespace gb::mdl_read
