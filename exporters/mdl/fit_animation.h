// A clip too long for the format's 16-bit channel offsets, fitted instead of refused (issue
// #17 §3): the compiler first orders the channel data so that the most streams reach theirs
// (anim_offsets.h); a sequence that still does not fit is split into consecutive sequences, or
// resampled at a lower rate, until it does.
#pragma once

#include "exporters/mdl/mdl_compiler.h"

#include <string>
#include <vector>

namespace gb {

enum class AnimationFit {
  Split,    // "name", "name_2", "name_3"... each a consecutive frame range, sharing end frames
  Resample, // fewer frames over the same time (every 2nd, 3rd... frame kept)
};

// "split" or "resample"; anything else throws gb::Error.
AnimationFit parse_animation_fit(const std::string& name);

// compile_model, with the sequences that overflow the channel offsets split or resampled in
// `scene` first (each change reported in `messages`, naming options.source_name). Throws what
// compile_model throws, and its channel-offset error when fitting cannot help.
compiled::Model compile_model_fitting(Scene& scene, const CompileOptions& options, AnimationFit fit,
                                      std::vector<std::string>* messages = nullptr);

} // namespace gb
