#include "exporters/mdl/fit_animation.h"

#include "core/error.h"
#include "exporters/mdl/anim_offsets.h"

#include <algorithm>
#include <cmath>

namespace gb {
namespace {

constexpr size_t kMaxSequenceName = 31; // mstudioseqdesc_t::label is char[32]
constexpr int kMaxAttempts = 12;

struct Range {
  int first = 0, last = 0; // SMD times, inclusive
};

Range frame_range(const Scene& scene, const Sequence& sequence) {
  if (sequence.blends.empty() || size_t(sequence.blends[0]) >= scene.animations.size()) return {};
  const Animation& a = scene.animations[size_t(sequence.blends[0])];
  return {std::max(a.first_frame, sequence.frame_start),
          std::min(a.first_frame + a.frame_count() - 1, sequence.frame_end)};
}

std::string part_name(const std::string& base, int part) {
  if (part == 0) return base;
  const std::string suffix = "_" + std::to_string(part + 1);
  return base.substr(0, kMaxSequenceName - suffix.size()) + suffix;
}

// `original` as `parts` consecutive sequences that share their boundary frames (the last
// frame of one is the first of the next, so that played in turn they do not jump).
std::vector<Sequence> split(const Scene& scene, const Sequence& original, int parts,
                            const std::string& source, std::vector<std::string>& lines) {
  const Range range = frame_range(scene, original);
  const int span = range.last - range.first;
  parts = std::max(1, std::min(parts, span));
  lines.push_back(source + ": sequence \"" + original.name + "\" (" + std::to_string(span + 1) +
                  " frames) does not fit the format's 16-bit channel offsets: split into " +
                  std::to_string(parts) + " consecutive sequences");
  std::vector<Sequence> out;
  for (int p = 0; p < parts; ++p) {
    Sequence part = original;
    part.name = part_name(original.name, p);
    part.frame_start = range.first + int(std::lround(double(span) * p / parts));
    part.frame_end = range.first + int(std::lround(double(span) * (p + 1) / parts));
    part.loop = false; // a part ends where the next starts, not where it started
    std::erase_if(part.events, [&](const Event& e) {
      const bool earlier = e.frame < part.frame_start && p > 0;
      const bool later = p + 1 < parts && e.frame >= part.frame_end;
      return earlier || later;
    });
    if (p > 0) part.pivots.clear();
    lines.push_back(source + ": sequence \"" + part.name + "\" starts at frame " +
                    std::to_string(part.frame_start - range.first) + " of \"" + original.name +
                    "\" (frames " + std::to_string(part.frame_start - range.first) + ".." +
                    std::to_string(part.frame_end - range.first) + ")");
    out.push_back(std::move(part));
  }
  return out;
}

// Every `step`-th frame of `animation` (its last frame kept), and the rate that keeps its time.
Animation resampled(const Animation& animation, int step, float* rate_factor) {
  const int n = animation.frame_count();
  const int m = std::max(2, (n - 1 + step - 1) / step + 1);
  Animation out = animation;
  out.poses.clear();
  for (int k = 0; k < m; ++k) {
    const int source = std::min(n - 1, int(std::lround(double(k) * (n - 1) / (m - 1))));
    for (int b = 0; b < animation.bone_count; ++b) out.poses.push_back(animation.pose(source, b));
  }
  *rate_factor = n > 1 ? float(m - 1) / float(n - 1) : 1.0f;
  out.fps = animation.fps * *rate_factor;
  return out;
}

Sequence resample(Scene& scene, const Sequence& original, int step, const std::string& source,
                  std::vector<std::string>& lines) {
  Sequence sequence = original;
  float factor = 1.0f;
  int frames_before = 0, frames_after = 0;
  for (int& blend : sequence.blends) {
    const Animation& animation = scene.animations[size_t(blend)];
    frames_before = animation.frame_count();
    Animation copy = resampled(animation, step, &factor);
    frames_after = copy.frame_count();
    scene.animations.push_back(std::move(copy));
    blend = int(scene.animations.size()) - 1;
  }
  const int first = scene.animations[size_t(sequence.blends[0])].first_frame;
  auto scaled = [&](int frame) { return first + int(std::lround((frame - first) * factor)); };
  if (sequence.frame_start > first) sequence.frame_start = scaled(sequence.frame_start);
  if (sequence.frame_end < first + frames_before - 1)
    sequence.frame_end = scaled(sequence.frame_end);
  for (Event& e : sequence.events) e.frame = scaled(e.frame);
  for (Pivot& p : sequence.pivots) p.start = scaled(p.start), p.end = scaled(p.end);
  sequence.fps = original.fps * factor;
  char text[256];
  std::snprintf(text, sizeof text,
                "sequence \"%s\": resampled from %.4g to %.4g fps (%d -> %d frames)",
                sequence.name.c_str(), double(original.fps), double(sequence.fps), frames_before,
                frames_after);
  lines.push_back(source + ": " + text);
  return sequence;
}

} // namespace

AnimationFit parse_animation_fit(const std::string& name) {
  if (name == "split") return AnimationFit::Split;
  if (name == "resample") return AnimationFit::Resample;
  fail_in_file("--fit-animation", "unknown value '" + name + "' (use split or resample)");
}

compiled::Model compile_model_fitting(Scene& scene, const CompileOptions& options, AnimationFit fit,
                                      std::vector<std::string>* messages) {
  const std::vector<Sequence> originals = scene.game.sequences;
  const std::vector<Animation> animations = scene.animations;
  std::vector<int> factor(originals.size(), 1); // parts, or resampling step, per original
  CompileOptions trial = options;
  trial.check_channel_offsets = false;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    std::vector<std::string> lines;
    std::vector<size_t> origin; // original index of each sequence built
    scene.animations = animations;
    scene.game.sequences.clear();
    for (size_t i = 0; i < originals.size(); ++i) {
      std::vector<Sequence> made;
      if (factor[i] == 1)
        made = {originals[i]};
      else if (fit == AnimationFit::Split)
        made = split(scene, originals[i], factor[i], options.source_name, lines);
      else
        made = {resample(scene, originals[i], factor[i], options.source_name, lines)};
      for (Sequence& s : made) scene.game.sequences.push_back(std::move(s)), origin.push_back(i);
    }
    std::vector<std::string> compile_messages;
    compiled::Model model = compile_model(scene, trial, &compile_messages);
    bool fits = true;
    for (size_t s = 0; s < model.sequences.size(); ++s) {
      const size_t offset = compile::largest_channel_offset(model.sequences[s], model.bones.size());
      if (offset <= compile::kMaxChannelOffset) continue;
      fits = false;
      int& f = factor[origin[s]];
      const double over = double(offset) / double(compile::kMaxChannelOffset);
      f = std::max(f + 1, int(std::ceil(f * over * 1.1)));
    }
    if (fits) {
      if (messages) {
        messages->insert(messages->end(), lines.begin(), lines.end());
        messages->insert(messages->end(), compile_messages.begin(), compile_messages.end());
      }
      return model;
    }
  }
  return compile_model(scene, options, messages); // fails with the channel-offset error
}

} // namespace gb
