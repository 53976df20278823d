// compile_links (studiomdl-behaviour.md §8.6, §4 $controller/$attachment): controllers and
// attachments bound to compiled bones; hitboxes are in links_hitboxes.cpp.
#include "core/error.h"
#include "exporters/mdl/sequence_steps.h"
#include "formats/mdl/mdl_layout.h"

#include <cmath>

namespace gb::compile {
namespace {

constexpr int kMouthChannel = 4;
constexpr size_t kSdkClientAttachments = 4;

// Motion channel (0..5 = X Y Z XR YR ZR) of a controller type, -1 for any other motion bit.
int controller_slot(uint32_t motion) {
  switch (motion) {
  case kMotionX:
    return 0;
  case kMotionY:
    return 1;
  case kMotionZ:
    return 2;
  case kMotionXR:
    return 3;
  case kMotionYR:
    return 4;
  case kMotionZR:
    return 5;
  default:
    return -1;
  }
}

// Valve's test for a full-circle rotation controller: start and end name the same whole degree
// modulo 360 (with C's truncating conversion and remainder).
bool wraps_around(float start, float end) {
  return int(start + 360.0f) % 360 == int(end + 360.0f) % 360;
}

void check_controller(const Controller& controller, const CompileOptions& options) {
  if (controller.channel < 0 || controller.channel > kMouthChannel)
    fail_in_file(options.source_name, "controller on bone \"" + controller.bone +
                                          "\" uses channel " + std::to_string(controller.channel) +
                                          ": use 0-3 or mouth");
}

void compile_controllers(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                         compiled::Model& model, std::vector<std::string>* messages) {
  model.controllers.clear();
  for (const Controller& controller : scene.game.controllers) {
    check_controller(controller, options);
    const uint32_t motion = controller.type & ~uint32_t(kMotionRLoop);
    const int slot = controller_slot(motion);
    const std::string what = "controller " + std::to_string(controller.channel);
    if (motion == 0) {
      if (messages)
        messages->push_back(what + " on bone \"" + controller.bone +
                            "\" has no motion type: dropped, as studiomdl does");
      continue;
    }
    if (slot < 0)
      fail_in_file(options.source_name, what + " on bone \"" + controller.bone +
                                            "\" has a type other than X Y Z XR YR ZR: "
                                            "the engine cannot drive it");
    compiled::Controller out;
    out.bone = require_compiled_bone(scene, table, options, controller.bone, what);
    out.type = controller.type;
    if (slot >= 3 && wraps_around(controller.start, controller.end)) out.type |= kMotionRLoop;
    out.start = controller.start;
    out.end = controller.end;
    out.index = controller.channel;
    model.bones[size_t(out.bone)].controller[size_t(slot)] = int(model.controllers.size());
    model.controllers.push_back(out);
  }
  if (model.controllers.size() > size_t(options.limits.controllers))
    fail_in_file(options.source_name, "model has " + std::to_string(model.controllers.size()) +
                                          " controllers, the engine allows " +
                                          std::to_string(options.limits.controllers) +
                                          ": remove controllers");
}

void compile_attachments(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                         compiled::Model& model, std::vector<std::string>* messages) {
  model.attachments.clear();
  for (size_t i = 0; i < scene.game.attachments.size(); ++i) {
    const Attachment& attachment = scene.game.attachments[i];
    compiled::Attachment out;
    out.name = attachment.name;
    out.bone = require_compiled_bone(scene, table, options, attachment.bone,
                                     "attachment " + std::to_string(i));
    out.origin = attachment.origin;
    model.attachments.push_back(out);
  }
  const size_t count = model.attachments.size();
  if (count > size_t(options.limits.attachments))
    fail_in_file(options.source_name,
                 "model has " + std::to_string(count) + " attachments, the engine allows " +
                     std::to_string(options.limits.attachments) + ": remove attachments");
  if (count > kSdkClientAttachments && messages)
    messages->push_back("model has " + std::to_string(count) +
                        " attachments: the Half-Life SDK client stops above 4 (Xash allows 64)");
}

} // namespace

void compile_links(const Scene& scene, const BoneTable& table, const CompileOptions& options,
                   compiled::Model& model, std::vector<std::string>* messages) {
  if (model.bones.size() != table.bones.size()) model.bones = table.bones;
  compile_controllers(scene, table, options, model, messages);
  compile_attachments(scene, table, options, model, messages);
  compile_hitboxes(scene, table, options, model, messages);
}

} // namespace gb::compile
