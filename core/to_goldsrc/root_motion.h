// Root motion of a converted clip (issue #17): a walk cycle whose root travels would, marked
// `loop`, have its last frame snapped back onto the first and walk away from its origin in the
// engine. Its travel is taken out as studiomdl's LX LY (LZ) would take it out, so that the engine
// moves the entity instead; a clip that travels without looping keeps its travel and no loop.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace gb {

enum class MotionMode {
  Auto, // a travelling clip that otherwise loops: extract the travel (LX LY, LZ if it climbs)
  Keep, // never extract: travel stays in the frames, and a travelling clip does not loop
  None, // remove the root travel from the frames (the clip walks in place), then loop if it does
};

// "auto", "keep" or "none"; anything else throws gb::Error.
MotionMode parse_motion_mode(const std::string& name);

// Root travel below this, per axis group (horizontal, vertical), is noise, not motion (units).
inline constexpr float kMinRootTravel = 0.1f;

// Travel of the scene's first root bone from the first frame to the last, SMD axes.
glm::vec3 root_travel(const Scene& scene, const Animation& animation);

// Sets sequence.loop and sequence.motion for the sequence made from `animation` (whose loop
// test, root positions aside, is `loops`); with MotionMode::None subtracts the travel from the
// root bones' frames. The compiler does the LX/LY/LZ extraction from the flags. One report line
// when the clip travels.
void choose_root_motion(const Scene& scene, Animation& animation, bool loops, MotionMode mode,
                        Sequence& sequence, std::vector<std::string>* report);

} // namespace gb
