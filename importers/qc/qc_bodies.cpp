// $body and $bodygroup: body parts and their models; each model's SMD is read at once.
#include "core/strings.h"
#include "importers/qc/qc_reader_state.h"

namespace gb::qc {

namespace {

// `reverse` and `scale f` after a model's SMD name; `same_line` for $body.
void read_model_options(ReaderState& state, QcTokenizer& in, BodyModel& model, bool same_line) {
  while (true) {
    const QcToken* next = same_line ? nullptr : in.peek();
    std::optional<QcToken> token;
    if (same_line) {
      token = in.next_on_line();
      if (!token) return;
    } else {
      if (!next ||
          (!equals_ignore_case(next->text, "reverse") && !equals_ignore_case(next->text, "scale")))
        return;
      token = in.next();
    }
    if (equals_ignore_case(token->text, "reverse")) {
      model.reverse = true;
    } else if (equals_ignore_case(token->text, "scale")) {
      model.scale =
          same_line ? float_on_line(state, in, "a scale") : to_float(state, in.expect("a scale"));
    } else {
      warn(state, *token, "unknown model option '" + token->text + "'; ignored");
    }
  }
}

BodyModel read_studio_model(ReaderState& state, QcTokenizer& in, const QcToken& name,
                            bool same_line) {
  BodyModel model;
  model.name = name.text;
  model.scale = state.scale;
  model.mesh = load_mesh(state, name);
  read_model_options(state, in, model, same_line);
  return model;
}

} // namespace

void read_body(ReaderState& state, QcTokenizer& in) {
  BodyPart part;
  part.name = in.expect_on_line("a body part name").text;
  QcToken smd = in.expect_on_line("a reference SMD name");
  // The SDK guide writes `$body studio "file"`; the name is then "studio", as in studiomdl.
  part.models.push_back(read_studio_model(state, in, smd, true));
  state.scene.game.body_parts.push_back(std::move(part));
}

void read_bodygroup(ReaderState& state, QcTokenizer& in) {
  BodyPart part;
  part.name = in.expect_on_line("a body group name").text;
  QcToken open = in.expect("{");
  if (open.text != "{")
    fail_at_line(open.file, open.line, open.column, "expected { after $bodygroup");
  while (true) {
    QcToken token = in.expect("} closing $bodygroup");
    if (token.text == "}") break;
    if (equals_ignore_case(token.text, "studio")) {
      QcToken smd = in.expect("a reference SMD name");
      part.models.push_back(read_studio_model(state, in, smd, false));
    } else if (equals_ignore_case(token.text, "blank")) {
      BodyModel blank;
      blank.name = "blank";
      part.models.push_back(blank);
    } // studiomdl ignores other tokens inside the braces
  }
  state.scene.game.body_parts.push_back(std::move(part));
}

} // namespace gb::qc
