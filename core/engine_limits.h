// The limits of the engines goldbridge writes models for, in one place (issue #15). Every layer
// that fits or checks a model reads them from here: core's fitting (bone merging, body parts,
// texture sizes, simplification), the compiler's checks, the command's option ranges and the
// `info --target` pre-flight. Dependency-free on purpose: the format, core and the CLI include it.
//
// goldsrc: Valve's studiomdl and engine (HLSDK common/studio.h and studiomdl.h; mdl-v10.md §15).
//   studiomdl stops at MAXSTUDIOBONES = 128 bones, so 127 reach a model; the 640 * 480 texture
//   budget (width * height + 768 palette bytes) is studiomdl's; sequences are 2048 (what
//   goldbridge's compiler has always allowed: MAXSTUDIOSEQUENCES of the later SDK tools).
// xash: Xash3D FWGS, engine/studio.h of github.com/FWGS/xash3d-fwgs (read at commit 633203e1):
//   MAXSTUDIOVERTS 16384 "max vertices per submodel" (the GL renderer's norms[] array has the
//   same size, so normals too), MAXSTUDIOSEQUENCES 256, MAXSTUDIOSKINS 256 "total textures",
//   MAXSTUDIOMESHES 256, MAXSTUDIOBONES 128 (all 128 usable: no compiler stops one short),
//   MAXSTUDIOMODELS 32, MAXSTUDIOBODYPARTS 32, MAXSTUDIOGROUPS 16, MAXSTUDIOCONTROLLERS 32,
//   MAXSTUDIOATTACHMENTS 64; textures up to IMAGE_MAXWIDTH x IMAGE_MAXHEIGHT = 8192 x 8192
//   (engine/common/imagelib/imagelib.h), no 640 * 480 budget (ref/gl/gl_studio.c allocates
//   width * height + 768 per texture). studio.h names no triangle, frame, event, blend, pivot,
//   skin-family, hitbox or transition limit, so those keep the goldsrc values (the format's and
//   studiomdl's own bounds). Its software renderer (ref/soft) holds only 1024 vertices per
//   submodel; the target is the GL renderer.
#pragma once

#include <string_view>

namespace gb {

enum class Target { GoldSrc, Xash };

struct EngineLimits {
  const char* name;        // as `--target` spells it
  const char* engine;      // for messages
  int bones;               // bones a compiled model may hold
  int vertices;            // unique vertices per submodel (counted by submodel_counts.h)
  int normals;             // unique normals per submodel (idem)
  int triangles;           // per submodel
  int meshes;              // meshes (one per texture) per submodel
  int body_parts;          // body parts
  int models;              // submodels in all body parts
  int sequences;           // sequences
  int textures;            // stored textures (skin references)
  int skin_families;       // $texturegroup families
  int controllers;         // bone controllers
  int attachments;         // attachments
  int hitboxes;            // hitboxes
  int sequence_groups;     // sequence groups, the main file's included
  int transition_nodes;    // $node numbers
  int blends;              // blends per sequence
  int frames;              // frames per sequence
  int events;              // events per sequence
  int pivots;              // pivots per sequence
  int texture_side;        // width and height of a texture
  long long texture_bytes; // width * height + 768 palette bytes
};

inline constexpr EngineLimits kGoldsrcLimits{
    .name = "goldsrc",
    .engine = "GoldSrc (Valve's studiomdl)",
    .bones = 127,
    .vertices = 2048,
    .normals = 2048,
    .triangles = 20000,
    .meshes = 256,
    .body_parts = 32,
    .models = 32,
    .sequences = 2048,
    .textures = 100,
    .skin_families = 32,
    .controllers = 8,
    .attachments = 64, // Xash's value, as goldbridge has always allowed; the SDK client uses 4
    .hitboxes = 128,
    .sequence_groups = 16,
    .transition_nodes = 100,
    .blends = 16,
    .frames = 2048,
    .events = 1023,
    .pivots = 255,
    .texture_side = 640 * 480 - 768, // no bound of its own: a one-texel-high strip in the budget
    .texture_bytes = 640 * 480,
};

inline constexpr EngineLimits kXashLimits{
    .name = "xash",
    .engine = "Xash3D FWGS",
    .bones = 128,
    .vertices = 16384,
    .normals = 16384,
    .triangles = 20000,
    .meshes = 256,
    .body_parts = 32,
    .models = 32,
    .sequences = 256,
    .textures = 256,
    .skin_families = 32,
    .controllers = 32,
    .attachments = 64,
    .hitboxes = 128,
    .sequence_groups = 16,
    .transition_nodes = 100,
    .blends = 16,
    .frames = 2048,
    .events = 1023,
    .pivots = 255,
    .texture_side = 8192,
    .texture_bytes = 8192LL * 8192 + 768,
};

constexpr const EngineLimits& engine_limits(Target target) {
  return target == Target::Xash ? kXashLimits : kGoldsrcLimits;
}

// "goldsrc" or "xash"; false for anything else.
constexpr bool parse_target(std::string_view name, Target* target) {
  if (name == kGoldsrcLimits.name)
    *target = Target::GoldSrc;
  else if (name == kXashLimits.name)
    *target = Target::Xash;
  else
    return false;
  return true;
}

// The largest power-of-two square texture side the target stores (goldsrc: 512, xash: 8192):
// what `--max-texture` may ask for, since textures are resized to powers of two.
constexpr int largest_square_texture(const EngineLimits& limits) {
  int side = 1;
  while (side * 2 <= limits.texture_side &&
         (long long)(side * 2) * (side * 2) + 768 <= limits.texture_bytes)
    side *= 2;
  return side;
}

} // namespace gb
