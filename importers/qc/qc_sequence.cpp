// $sequence (studiomdl-behaviour.md §5). Options are read from the command's line until a `{`
// opens a block, then across lines until the braces balance. Leniencies: a `{` opening the next
// line is taken as the block (studiomdl would skip it silently), keywords match whole words
// (studiomdl's prefix match misreads SMDs called e.g. `frame_walk`), a single-line event only
// takes its option text when that text is quoted or not a keyword.
#include "core/hl_names.h"
#include "core/strings.h"
#include "importers/qc/qc_reader_state.h"

#include <set>

namespace gb::qc {

namespace {

constexpr int kMaxBlockDepth = 256; // the bound every nested reader has (JSON, FBX)

class SequenceReader {
public:
  SequenceReader(ReaderState& state, QcTokenizer& in) : state_(state), in_(in) {}

  void read(const QcToken& command) {
    seq_.name = in_.expect_on_line("a sequence name").text;
    seq_.origin = state_.origin;
    seq_.rotate_degrees = state_.origin_rotate;
    seq_.scale = state_.scale;
    seq_.group = state_.group;
    Sequence* existing = state_.fragment ? converted_sequence(seq_.name) : nullptr;
    if (existing) { // a fragment adds to the sequence the conversion made (fps, loop)
      seq_ = *existing;
      seq_.blends.clear();
      seq_.motion = 0; // motion flags the fragment gives replace the conversion's (issue #17)
    }
    while (auto token = next_token()) option(*token);
    if (existing && !motion_given_) seq_.motion = existing->motion;
    if (depth_ > 0)
      fail_at_line(command.file, command.line, command.column,
                   "$sequence \"" + seq_.name + "\": { not closed before the end of the file");
    if (seq_.blends.empty())
      fail_at_line(command.file, command.line, command.column,
                   "$sequence \"" + seq_.name + "\" names no animation SMD");
    if (state_.fragment && !existing && !fps_given_)
      seq_.fps = state_.scene.animations[size_t(seq_.blends.front())].fps;
    if (existing)
      *existing = std::move(seq_);
    else
      state_.scene.game.sequences.push_back(std::move(seq_));
  }

private:
  Sequence* converted_sequence(const std::string& name) {
    for (Sequence& sequence : state_.scene.game.sequences)
      if (equals_ignore_case(sequence.name, name)) return &sequence;
    return nullptr;
  }

  std::optional<QcToken> next_token() {
    if (depth_ > 0) return in_.next();
    if (auto token = in_.next_on_line()) return token;
    const QcToken* ahead = in_.peek();
    if (!opened_ && ahead && ahead->text == "{") return in_.next(); // `{` on the next line
    return std::nullopt;
  }

  QcToken argument(const std::string& what) {
    return depth_ > 0 ? in_.expect(what) : in_.expect_on_line(what);
  }
  float number(const std::string& what) { return to_float(state_, argument(what)); }
  int integer(const std::string& what) { return to_int(state_, argument(what)); }

  static bool is_keyword(const std::string& text) {
    static const std::set<std::string> words = {
        "{",      "}",      "deform",     "event",       "pivot",    "fps",
        "origin", "rotate", "scale",      "loop",        "frame",    "frames",
        "blend",  "node",   "transition", "rtransition", "animation"};
    const std::string lower = to_lower_ascii(text);
    return words.count(lower) || motion_flag(text) || starts_with_ignore_case(text, "ACT_");
  }

  void event() {
    Event e;
    e.event = integer("an event number");
    e.frame = integer("an event frame");
    const QcToken* ahead = in_.peek();
    const bool same_line = ahead && !ahead->first_on_line;
    if (ahead && same_line && ahead->text != "{" && ahead->text != "}" &&
        (ahead->quoted || !is_keyword(ahead->text)))
      e.options = in_.next()->text;
    seq_.events.push_back(std::move(e));
  }

  // Every `blend` sets axis 0, as in studiomdl (the Valve-compiled corpus man.mdl, written
  // from `blend XR .. blend YR ..`, stores only YR); the QC has no way to fill axis 1.
  void blend() {
    QcToken type = argument("a blend type");
    if (blend_count_++ > 0)
      warn(state_, type, "a second blend replaces the first, as in studiomdl");
    BlendAxis& axis = seq_.blend_axes[0];
    axis.type = motion_flag(type.text);
    if (!axis.type) warn(state_, type, "blend type '" + type.text + "' is not a motion name");
    axis.start = number("a blend start");
    axis.end = number("a blend end");
  }

  void activity(const QcToken& token) {
    seq_.activity = activity_number(token.text);
    std::string canonical = activity_name(seq_.activity);
    seq_.activity_name = canonical.empty() ? token.text : canonical;
    if (!seq_.activity) warn(state_, token, "unknown activity " + token.text);
    seq_.activity_weight = integer("an activity weight");
  }

  void option(const QcToken& token) {
    const std::string word = to_lower_ascii(token.text);
    if (word == "{") {
      // Options nest no deeper than one block; the bound keeps a hostile file's millions of
      // `{` from being read as one endless sequence.
      if (++depth_ > kMaxBlockDepth)
        fail_at_line(token.file, token.line, token.column,
                     "$sequence blocks nested deeper than " + std::to_string(kMaxBlockDepth) +
                         " levels");
      opened_ = true;
    } else if (word == "}") {
      if (depth_ == 0)
        warn(state_, token, "unmatched }");
      else
        --depth_;
    } else if (word == "deform") {
    } else if (word == "event") {
      event();
    } else if (word == "pivot") {
      Pivot pivot;
      pivot.index = integer("a pivot index");
      pivot.start = integer("a pivot start");
      pivot.end = integer("a pivot end");
      seq_.pivots.push_back(pivot);
    } else if (word == "fps") {
      seq_.fps = number("frames per second");
      fps_given_ = true;
    } else if (word == "origin") {
      seq_.origin.x = number("origin x");
      seq_.origin.y = number("origin y");
      seq_.origin.z = number("origin z");
    } else if (word == "rotate") {
      seq_.rotate_degrees = number("an angle");
    } else if (word == "scale") {
      seq_.scale = number("a scale");
    } else if (word == "loop") {
      seq_.loop = true;
    } else if (word == "frame" || word == "frames") {
      seq_.frame_start = integer("a start frame");
      seq_.frame_end = integer("an end frame");
    } else if (word == "blend") {
      blend();
    } else if (word == "node") {
      seq_.entry_node = seq_.exit_node = integer("a node number");
    } else if (word == "transition" || word == "rtransition") {
      seq_.entry_node = integer("an entry node");
      seq_.exit_node = integer("an exit node");
      if (word == "rtransition") seq_.reversible = true;
    } else if (uint32_t flag = motion_flag(token.text)) {
      seq_.motion |= flag;
      motion_given_ = true;
    } else if (word == "animation") {
      seq_.blends.push_back(load_animation(state_, argument("an animation SMD name")));
    } else if (starts_with_ignore_case(token.text, "ACT_")) {
      activity(token);
    } else {
      seq_.blends.push_back(load_animation(state_, token));
    }
  }

  ReaderState& state_;
  QcTokenizer& in_;
  Sequence seq_;
  int depth_ = 0;
  bool opened_ = false;
  bool fps_given_ = false;
  bool motion_given_ = false;
  int blend_count_ = 0;
};

} // namespace

void read_sequence(ReaderState& state, QcTokenizer& in) {
  const QcToken command = in.last(); // copied: reading moves last()
  SequenceReader reader(state, in);
  reader.read(command);
}

} // namespace gb::qc
