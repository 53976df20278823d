// A deterministic software renderer of compiled models (what the engine draws): a model in
// engine terms (formats/mdl/compiled_model.h) and a few plain choices in, RGBA pixels out. No
// GPU, no display: integer edge functions and a z-buffer, so the same inputs give the same
// bytes on every machine. Orthographic projection: the view a modder checks a model with.
#pragma once

#include "formats/mdl/compiled_model.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace gb::render {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels; // width * height * 4, top row first
};

// Where the camera looks from: yaw about the up axis (0 = in front of the model, which faces
// the engine's +X; 90 = at its left side), pitch above the horizon (90 = from the top).
struct View {
  float yaw_degrees = 45.0f;
  float pitch_degrees = 20.0f;
};

// "front", "side", "top", "three-quarter"; throws gb::Error naming the choices otherwise.
View named_view(const std::string& name);

// What is drawn. Indices are checked by check_pose (a message naming the valid range).
struct PoseChoice {
  int sequence = 0;
  int frame = 0;
  bool bind = false; // the bind pose (turned to face +X like the sequences)
  int skin = 0;      // skin family
  int body = 0;      // bodygroup value (engine rule: submodel = body / base % count)
};

struct Style {
  std::array<uint8_t, 4> background{64, 64, 64, 255}; // alpha 0 = transparent
  bool lit = true; // one light plus ambient; false draws the texels as they are
};

// The orthographic camera: screen axes in model space, the point at the image centre, and the
// scale. `toward` points from the model to the camera.
struct Camera {
  glm::vec3 right{0.0f, 1.0f, 0.0f};
  glm::vec3 up{0.0f, 0.0f, 1.0f};
  glm::vec3 toward{1.0f, 0.0f, 0.0f};
  glm::vec3 centre{0.0f};
  float pixels_per_unit = 1.0f;
  int width = 512;
  int height = 512;
};

// Throws gb::Error (naming `source`) when the sequence, frame, skin or body is out of range.
void check_pose(const compiled::Model& model, const PoseChoice& pose, const std::string& source);

// A camera that frames every vertex of the chosen submodels over all frames of the sequence
// (or the bind pose), so that a walk stays in view, with a margin.
Camera frame_camera(const compiled::Model& model, const PoseChoice& pose, const View& view,
                    int width, int height);

RgbaImage render_model(const compiled::Model& model, const PoseChoice& pose, const Camera& camera,
                       const Style& style);

// PNG bytes of `image` (libpng through the glTF exporter's encoder: no time or text chunks).
std::vector<uint8_t> encode_png(const RgbaImage& image);

} // namespace gb::render
