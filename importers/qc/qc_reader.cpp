// read_qc: the command loop. Like studiomdl, tokens are read until one starts with `$`; other
// lines are skipped. Unknown commands become warnings instead of stopping the compile.
#include "importers/qc/qc_reader.h"

#include "core/strings.h"
#include "importers/qc/qc_reader_state.h"

#include <cstdlib>

namespace gb {

namespace fs = std::filesystem;

namespace qc {

SourcePosition position_of(const QcToken& token) {
  SourcePosition where;
  where.file = token.file;
  where.line = token.line;
  where.column = token.column;
  return where;
}

std::string where_text(const QcToken& token) {
  return token.file + ":" + std::to_string(token.line);
}

void warn(ReaderState& state, const QcToken& at, const std::string& text) {
  state.scene.warnings.push_back(where_text(at) + ": " + text);
}

float to_float(ReaderState& state, const QcToken& token) {
  const char* begin = token.text.c_str();
  char* end = nullptr;
  double value = std::strtod(begin, &end);
  if (end == begin) {
    warn(state, token, "'" + token.text + "' is not a number, read as 0");
    return 0.0f;
  }
  return float(value);
}

int to_int(ReaderState& state, const QcToken& token) {
  const char* begin = token.text.c_str();
  char* end = nullptr;
  long value = std::strtol(begin, &end, 10);
  if (end == begin) {
    warn(state, token, "'" + token.text + "' is not a number, read as 0");
    return 0;
  }
  if (value > 0x7fffffffL || value < -0x7fffffffL) return value > 0 ? 0x7fffffff : -0x7fffffff;
  return int(value);
}

float float_on_line(ReaderState& state, QcTokenizer& in, const std::string& what) {
  return to_float(state, in.expect_on_line(what));
}

int int_on_line(ReaderState& state, QcTokenizer& in, const std::string& what) {
  return to_int(state, in.expect_on_line(what));
}

glm::vec3 vec3_on_line(ReaderState& state, QcTokenizer& in, const std::string& what) {
  glm::vec3 v;
  v.x = float_on_line(state, in, what + " x");
  v.y = float_on_line(state, in, what + " y");
  v.z = float_on_line(state, in, what + " z");
  return v;
}

int use_material(ReaderState& state, const std::string& name, const MaterialOrigin& origin) {
  int index = find_material(state.scene, name);
  if (index >= 0) return index;
  if (state.fragment)
    fail_at_line(origin.where.file, origin.where.line, origin.where.column,
                 "the model has no texture called \"" + name + "\"");
  Material material;
  material.name = name;
  // studiomdl gives every texture whose name contains "chrome" CHROME | FLATSHADE (§11.1).
  if (contains_ignore_case(name, "chrome")) material.flags |= kChrome | kFlatshade;
  state.scene.materials.push_back(material);
  state.material_origins.push_back(origin);
  return int(state.scene.materials.size()) - 1;
}

static void run_command(ReaderState& state, QcTokenizer& in, const QcToken& command) {
  std::string name = to_lower_ascii(command.text);
  if (name == "$body" || name == "$bodygroup" || name == "$model") state.any_body_command = true;
  const bool known_before = state.any_known_command;
  state.any_known_command = true;
  if (name == "$body") return read_body(state, in);
  if (name == "$bodygroup") return read_bodygroup(state, in);
  if (name == "$sequence") return read_sequence(state, in);
  if (read_simple_command(state, in, command)) return;
  state.any_known_command = known_before;
  warn(state, command, "unknown command " + command.text);
  in.skip_line();
}

void run_commands(ReaderState& state, QcTokenizer& in) {
  while (auto token = in.next()) {
    if (token->text.empty() || token->text[0] != '$') {
      in.skip_line(); // studiomdl skips every line that does not start with a command
      continue;
    }
    run_command(state, in, *token);
  }
}

} // namespace qc

Scene read_qc(const fs::path& qc_path, const QcReadOptions& options) {
  DiskFileSource disk;
  qc::ReaderState state;
  state.files = options.files ? options.files : &disk;
  state.options = options;
  state.qc_dir = qc_path.parent_path();
  if (state.qc_dir.empty()) state.qc_dir = ".";
  std::vector<std::string> warnings;
  QcTokenizer in(*state.files, qc_path, state.qc_dir, &warnings);
  qc::run_commands(state, in);
  if (!state.any_body_command && !state.any_known_command)
    fail_in_file(qc_path.string(), "no $body, $model or $bodygroup and no other QC command: the "
                                   "file describes no model (is it a QC?)");
  qc::finish_meshes(state);
  qc::finish_animations(state);
  if (options.load_textures) qc::load_textures(state);
  warnings.insert(warnings.end(), state.scene.warnings.begin(), state.scene.warnings.end());
  state.scene.warnings = std::move(warnings);
  return std::move(state.scene);
}

} // namespace gb
