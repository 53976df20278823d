// QC scene -> .mdl: what Valve's studiomdl does (studiomdl-behaviour.md), with its bugs fixed
// where the notes recommend it (§17).
#pragma once

#include "core/engine_limits.h"
#include "core/scene.h"
#include "formats/mdl/compiled_model.h"

#include <filesystem>
#include <string>
#include <vector>

namespace gb {

struct CompileOptions {
  float normal_merge_degrees = 2.0f;                                     // -a
  bool print_hitboxes = false;                                           // -h
  bool ignore_parent_errors = false;                                     // -i
  std::vector<std::pair<std::string, std::string>> texture_replacements; // -t tex [src]
  std::string source_name; // the QC or source file, for messages
  // Refuse a sequence whose channel streams cannot all start within the format's 16-bit
  // offsets; compile_model_fitting (fit_animation.h) turns it off while it fits them.
  bool check_channel_offsets = true;
  EngineLimits limits = kGoldsrcLimits; // --target: the engine the model is for
};

// Checks every engine limit first; throws gb::Error naming the SMD or texture, the count, the
// limit and what to do. `messages` receives what studiomdl would print (e.g. -h hitboxes).
compiled::Model compile_model(const Scene& scene, const CompileOptions& options,
                              std::vector<std::string>* messages = nullptr);

struct MdlFiles {
  std::string main;                // name.mdl
  std::string textures;            // nameT.mdl, empty unless external textures
  std::vector<std::string> groups; // name01.mdl, name02.mdl, ...
};

// Serialises a compiled model, byte-deterministic, 4-byte aligned, pixel data last.
// Messages name `source_name` (the file the user gave), else the model's header name.
MdlFiles serialize_model(const compiled::Model& model, const std::string& source_name = {});

// The files of a model written to `output`: `output`, then <stem>T.mdl and <stem>NN.mdl beside
// it when the model has them (the names write_model_files gives). Throws gb::Error when more
// than 99 sequence groups cannot be named so.
std::vector<std::filesystem::path> model_file_paths(const MdlFiles& files,
                                                    const std::filesystem::path& output);

// Writes name.mdl (+ T.mdl + NN.mdl) next to `output`, each atomically, companions first.
void write_model_files(const MdlFiles& files, const std::filesystem::path& output);

} // namespace gb
