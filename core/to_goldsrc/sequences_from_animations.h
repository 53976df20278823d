// Animations of a glTF/FBX/OBJ scene become Half-Life sequences: one sequence per animation,
// its name made safe for the engine's 32-byte label, its rate kept, and `loop` set when the
// animation ends in the pose it starts in (so an idle or a walk cycle repeats in the engine).
#pragma once

#include "core/scene.h"
#include "core/to_goldsrc/root_motion.h"

#include <string>
#include <vector>

namespace gb {

// True when the last frame's pose equals the first's: every rotation (root bones' included)
// within 1 degree and every non-root position within 0.1 units. Root positions are not
// compared, because a walk cycle travels; its travel is what motion extraction (LX LY) takes
// out (root_motion.h). This is the "otherwise loops" test of issue #17.
bool animation_loops(const Scene& scene, const Animation& animation);

// Makes every animation pose every bone: a bone glTF or FBX does not animate stays at its rest
// (node) pose, while the compiler, like studiomdl, would give a bone missing from an animation
// its reference (bind) pose, which differs when inverse bind matrices are not the rest pose.
void pose_every_bone(Scene& scene);

// Adds one sequence per animation when the scene has none yet (a scene from a QC or an MDL
// already has its own) and has bones; a scene without animations gets "idle", one frame of the
// rest pose,
// since the engine needs at least one sequence. One report line per sequence, and one per clip
// whose root travels (root_motion.h: extracted as LX LY, kept, or removed, by `motion`).
void add_sequences_for_animations(Scene& scene, std::vector<std::string>* report,
                                  MotionMode motion = MotionMode::Auto);

} // namespace gb
