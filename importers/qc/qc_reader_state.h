// What the QC reader carries from command to command (internal to goldbridge_import_qc).
#pragma once

#include "core/error.h"
#include "core/file_source.h"
#include "core/scene.h"
#include "importers/qc/qc_reader.h"
#include "importers/qc/qc_tokenizer.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gb::qc {

// An SMD as it was read, kept until every body is known (bones are final only then).
struct LoadedAnimation {
  Scene smd;            // parse_smd result
  SourcePosition where; // the $sequence that first named it
  std::string file;     // the SMD as found
};

struct LoadedMesh {
  std::vector<uint8_t> has_bone; // per scene bone: listed in this SMD's nodes
  std::vector<BonePose> pose;    // per scene bone: this SMD's skeleton pose
};

struct MaterialOrigin {
  SourcePosition where; // the QC command that first referenced it
  std::string smd;      // the SMD that used it, empty for $texrendermode/$texturegroup
  std::filesystem::path smd_dir;
};

struct ReaderState {
  const FileSource* files = nullptr;
  QcReadOptions options;
  std::filesystem::path qc_dir; // relative paths start here
  Scene scene;
  std::optional<std::string> cd; // $cd as written
  std::vector<std::string> cdtextures;
  float scale = 1.0f;
  glm::vec3 origin{0.0f};
  float origin_rotate = 0.0f; // degrees added to the built-in 90
  int group = 0;
  std::map<std::string, int> mesh_by_path;      // resolved SMD path -> Scene::meshes index
  std::map<std::string, int> animation_by_path; // resolved SMD path -> Scene::animations index
  std::vector<LoadedMesh> meshes;
  std::vector<LoadedAnimation> animations;
  std::vector<MaterialOrigin> material_origins; // per Scene::materials entry
  // A QC fragment applied to a converted model (qc_fragment.h): animations and textures are
  // the model's own, found by name; nothing is loaded from SMD or BMP files.
  bool fragment = false;
  // A $body, $model or $bodygroup was read, or any other command goldbridge knows. A QC with
  // neither (an empty file, text that is not a QC) describes no model: it used to compile to
  // a model of 0 bones. Known commands alone are a model: a texture-only or animation-only
  // model (ns/null.mdl) decompiles to a QC without bodies, which must compile back.
  bool any_body_command = false;
  bool any_known_command = false;
};

SourcePosition position_of(const QcToken& token);
std::string where_text(const QcToken& token); // "file:line"
void warn(ReaderState& state, const QcToken& at, const std::string& text);

// atof/atoi with a warning (and 0) for text that is not a number, as studiomdl reads 0.
float to_float(ReaderState& state, const QcToken& token);
int to_int(ReaderState& state, const QcToken& token);
float float_on_line(ReaderState& state, QcTokenizer& in, const std::string& what);
int int_on_line(ReaderState& state, QcTokenizer& in, const std::string& what);
glm::vec3 vec3_on_line(ReaderState& state, QcTokenizer& in, const std::string& what);

// The material called `name` (case ignored), created when new.
int use_material(ReaderState& state, const std::string& name, const MaterialOrigin& origin);

// Runs every command of the QC (or fragment) `in` reads.
void run_commands(ReaderState& state, QcTokenizer& in);

// Commands, one family per file.
void read_body(ReaderState& state, QcTokenizer& in);      // $body
void read_bodygroup(ReaderState& state, QcTokenizer& in); // $bodygroup
void read_sequence(ReaderState& state, QcTokenizer& in);  // $sequence
// Everything else; false when `command` is unknown.
bool read_simple_command(ReaderState& state, QcTokenizer& in, const QcToken& command);

// Loading and merging SMDs.
int load_mesh(ReaderState& state, const QcToken& name);      // Scene::meshes index
int load_animation(ReaderState& state, const QcToken& name); // Scene::animations index
void finish_meshes(ReaderState& state);                      // bind poses for the final bone table
void finish_animations(ReaderState& state); // remap every animation to the final bone table
void load_textures(ReaderState& state);

} // namespace gb::qc
