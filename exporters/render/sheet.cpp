#include "exporters/render/sheet.h"

#include "exporters/render/font.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace gb::render {

namespace {

constexpr int kLabel = 12;  // label strip above a row
constexpr int kColumns = 6; // tiles per row at most
const std::array<uint8_t, 4> kInk{255, 255, 255, 255};
const std::array<uint8_t, 4> kStrip{24, 24, 24, 255};

struct Tile {
  PoseChoice pose;
  std::string label; // drawn in the tile's corner, may be empty
};

struct Row {
  std::string label;
  std::vector<Tile> tiles;
  bool shared_framing = false; // the frames of one sequence: one camera for the whole row
};

void fill(RgbaImage& image, int x, int y, int w, int h, const std::array<uint8_t, 4>& colour) {
  for (int py = std::max(0, y); py < std::min(image.height, y + h); ++py)
    for (int px = std::max(0, x); px < std::min(image.width, x + w); ++px)
      std::copy(colour.begin(), colour.end(),
                image.pixels.begin() + long((size_t(py) * size_t(image.width) + size_t(px)) * 4));
}

void paste(RgbaImage& sheet, const RgbaImage& tile, int x, int y) {
  for (int row = 0; row < tile.height; ++row)
    std::copy_n(
        tile.pixels.begin() + long(size_t(row) * size_t(tile.width) * 4), size_t(tile.width) * 4,
        sheet.pixels.begin() + long((size_t(y + row) * size_t(sheet.width) + size_t(x)) * 4));
}

std::string fps_text(float fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", double(fps));
  return text;
}

// Bounds on what one sheet holds (the format allows 2048 sequences): 200 rows of 3 tiles at
// 160 x 172 pixels is 63 MiB of RGBA; the label says what was left out.
constexpr size_t kMaxSequenceRows = 200;
constexpr size_t kMaxSkinTiles = 60;

std::vector<Row> sheet_rows(const compiled::Model& model) {
  std::vector<Row> rows;
  const size_t shown = std::min(model.sequences.size(), kMaxSequenceRows);
  for (size_t s = 0; s < shown; ++s) {
    const compiled::Sequence& seq = model.sequences[s];
    Row row{seq.name + "  " + std::to_string(seq.frame_count) + " frames  " + fps_text(seq.fps) +
                " fps",
            {},
            true};
    const int last = std::max(0, seq.frame_count - 1);
    for (int frame : {0, last / 2, last})
      row.tiles.push_back(
          Tile{PoseChoice{int(s), frame, false, 0, 0}, "frame " + std::to_string(frame)});
    rows.push_back(std::move(row));
  }
  if (shown < model.sequences.size())
    rows.back().label += "  (first " + std::to_string(shown) + " of " +
                         std::to_string(model.sequences.size()) + " sequences shown)";
  const size_t families = std::max<size_t>(1, model.skin_families.size());
  Row skins{"skins  " + std::to_string(families), {}, false};
  for (size_t f = 0; f < std::min(families, kMaxSkinTiles); ++f)
    skins.tiles.push_back(Tile{PoseChoice{0, 0, false, int(f), 0}, "skin " + std::to_string(f)});
  rows.push_back(std::move(skins));
  Row bodies{"bodygroups", {}, false};
  for (const compiled::BodyPart& part : model.body_parts)
    if (part.models.size() > 1) // a part without a choice shows in every tile already
      for (size_t m = 0; m < part.models.size(); ++m)
        bodies.tiles.push_back(Tile{PoseChoice{0, 0, false, 0, int(m) * std::max(1, part.base)},
                                    part.name + " " + std::to_string(m)});
  if (!bodies.tiles.empty()) rows.push_back(std::move(bodies));
  return rows;
}

} // namespace

RgbaImage render_sheet(const compiled::Model& model, const View& view, const Style& style) {
  std::vector<Row> rows = sheet_rows(model);
  // Rows longer than the sheet wrap onto further lines of tiles under the same label.
  int lines = 0;
  for (const Row& row : rows)
    lines += std::max<int>(1, (int(row.tiles.size()) + kColumns - 1) / kColumns);
  size_t widest = 3;
  for (const Row& row : rows)
    widest = std::max(widest, std::min<size_t>(row.tiles.size(), kColumns));
  RgbaImage sheet;
  sheet.width = int(widest) * kSheetTile;
  sheet.height = lines * kSheetTile + int(rows.size()) * kLabel;
  sheet.pixels.resize(size_t(sheet.width) * size_t(sheet.height) * 4);
  fill(sheet, 0, 0, sheet.width, sheet.height, style.background);
  int y = 0;
  for (const Row& row : rows) {
    fill(sheet, 0, y, sheet.width, kLabel, kStrip);
    draw_text(sheet, 3, y + 3, row.label, sheet.width - 6, kInk);
    y += kLabel;
    const Camera shared = row.shared_framing && !row.tiles.empty()
                              ? frame_camera(model, row.tiles[0].pose, view, kSheetTile, kSheetTile)
                              : Camera{};
    for (size_t t = 0; t < row.tiles.size(); ++t) {
      if (t > 0 && t % kColumns == 0) y += kSheetTile;
      const Tile& tile = row.tiles[t];
      const Camera camera = row.shared_framing
                                ? shared
                                : frame_camera(model, tile.pose, view, kSheetTile, kSheetTile);
      RgbaImage picture = render_model(model, tile.pose, camera, style);
      draw_text(picture, 3, kSheetTile - kGlyphHeight - 3, tile.label, kSheetTile - 6, kInk);
      paste(sheet, picture, int(t % kColumns) * kSheetTile, y);
    }
    y += kSheetTile;
  }
  return sheet;
}

} // namespace gb::render
