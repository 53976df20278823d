// The binary layout of GoldSrc studio models, version 10 (../shared/docs/mdl-v10.md), defined
// once for the mdl importer and the mdl exporter. Plain structs whose sizes and field offsets
// equal the file's; every multi-byte field is little-endian, which is also this host's order
// (checked below), so a struct is read or written with one memcpy.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace gb::mdl {

static_assert(std::endian::native == std::endian::little, "the MDL layout assumes little-endian");

constexpr int32_t kIdentStudio = 0x54534449;   // "IDST": main and texture files
constexpr int32_t kIdentSequence = 0x51534449; // "IDSQ": sequence-group files
constexpr int32_t kVersion = 10;

// The engines' limits are in core/engine_limits.h (per target); this is the format's own bound:
// studiomdl's strips and fans hold at most 127 corners (mdl-v10.md §15).
constexpr int kMaxStripLength = 127;

// Name field sizes.
constexpr int kShortName = 32; // bones, attachments, sequence labels, sequence-group labels
constexpr int kLongName = 64;  // header, group file names, body parts, models, textures, events

struct Vec3 {
  float x, y, z;
};

struct Header { // studiohdr_t
  int32_t id;
  int32_t version;
  char name[64];
  int32_t length;
  Vec3 eyeposition;
  Vec3 min, max;     // movement hull ($bbox)
  Vec3 bbmin, bbmax; // clipping box ($cbox)
  int32_t flags;
  int32_t numbones, boneindex;
  int32_t numbonecontrollers, bonecontrollerindex;
  int32_t numhitboxes, hitboxindex;
  int32_t numseq, seqindex;
  int32_t numseqgroups, seqgroupindex;
  int32_t numtextures, textureindex, texturedataindex;
  int32_t numskinref, numskinfamilies, skinindex;
  int32_t numbodyparts, bodypartindex;
  int32_t numattachments, attachmentindex;
  int32_t soundtable, soundindex, soundgroups, soundgroupindex; // unused, 0
  int32_t numtransitions, transitionindex;
};

struct SequenceHeader { // studioseqhdr_t, the start of an NN.mdl
  int32_t id;
  int32_t version;
  char name[64];
  int32_t length;
};

struct Bone { // mstudiobone_t
  char name[32];
  int32_t parent;
  int32_t flags;
  int32_t bonecontroller[6]; // X Y Z XR YR ZR, -1 = none
  float value[6];            // default pose
  float scale[6];            // quantisation step per channel
};

struct BoneController { // mstudiobonecontroller_t
  int32_t bone;
  int32_t type;
  float start, end;
  int32_t rest;
  int32_t index; // 0..3 entity controllers, 4 mouth
};

struct Hitbox { // mstudiobbox_t
  int32_t bone;
  int32_t group;
  Vec3 bbmin, bbmax;
};

struct SequenceGroup { // mstudioseqgroup_t
  char label[32];
  char name[64];
  int32_t unused1, unused2;
};

struct SequenceDesc { // mstudioseqdesc_t
  char label[32];
  float fps;
  int32_t flags; // bit 0 LOOPING
  int32_t activity, actweight;
  int32_t numevents, eventindex;
  int32_t numframes;
  int32_t numpivots, pivotindex;
  int32_t motiontype, motionbone;
  Vec3 linearmovement;
  int32_t automoveposindex, automoveangleindex;
  Vec3 bbmin, bbmax;
  int32_t numblends, animindex;
  int32_t blendtype[2];
  float blendstart[2], blendend[2];
  int32_t blendparent;
  int32_t seqgroup;
  int32_t entrynode, exitnode, nodeflags;
  int32_t nextseq;
};

struct Event { // mstudioevent_t
  int32_t frame;
  int32_t event;
  int32_t type;
  char options[64];
};

struct Pivot { // mstudiopivot_t
  Vec3 org;
  int32_t start, end;
};

struct Attachment { // mstudioattachment_t
  char name[32];
  int32_t type;
  int32_t bone;
  Vec3 org;
  Vec3 vectors[3];
};

struct Anim { // mstudioanim_t: per channel, offset from this struct to its value stream, 0 = none
  uint16_t offset[6];
};

union AnimValue { // mstudioanimvalue_t
  struct {
    uint8_t valid;
    uint8_t total;
  } num;
  int16_t value;
};

struct BodyPart { // mstudiobodyparts_t
  char name[64];
  int32_t nummodels;
  int32_t base;
  int32_t modelindex;
};

struct Texture { // mstudiotexture_t
  char name[64];
  int32_t flags;
  int32_t width, height;
  int32_t index; // offset of width*height indices then 768 palette bytes
};

struct Model { // mstudiomodel_t
  char name[64];
  int32_t type;
  float boundingradius;
  int32_t nummesh, meshindex;
  int32_t numverts, vertinfoindex, vertindex;
  int32_t numnorms, norminfoindex, normindex;
  int32_t numgroups, groupindex;
};

struct Mesh { // mstudiomesh_t
  int32_t numtris, triindex;
  int32_t skinref;
  int32_t numnorms, normindex;
};

struct TriVertex { // one record of the triangle command stream
  int16_t vertindex, normindex, s, t;
};

constexpr int32_t kSequenceLooping = 0x1;
constexpr int32_t kNodeReversible = 0x1;

static_assert(sizeof(Vec3) == 12);
static_assert(sizeof(Header) == 244);
static_assert(sizeof(SequenceHeader) == 76);
static_assert(sizeof(Bone) == 112);
static_assert(sizeof(BoneController) == 24);
static_assert(sizeof(Hitbox) == 32);
static_assert(sizeof(SequenceGroup) == 104);
static_assert(sizeof(SequenceDesc) == 176);
static_assert(sizeof(Event) == 76);
static_assert(sizeof(Pivot) == 20);
static_assert(sizeof(Attachment) == 88);
static_assert(sizeof(Anim) == 12);
static_assert(sizeof(AnimValue) == 2);
static_assert(sizeof(BodyPart) == 76);
static_assert(sizeof(Texture) == 80);
static_assert(sizeof(Model) == 112);
static_assert(sizeof(Mesh) == 20);
static_assert(sizeof(TriVertex) == 8);
static_assert(offsetof(Header, length) == 72);
static_assert(offsetof(Header, flags) == 136);
static_assert(offsetof(Header, numtransitions) == 236);
static_assert(offsetof(SequenceDesc, linearmovement) == 76);
static_assert(offsetof(SequenceDesc, numblends) == 120);
static_assert(offsetof(SequenceDesc, seqgroup) == 156);
static_assert(offsetof(Model, numverts) == 80);

} // namespace gb::mdl
