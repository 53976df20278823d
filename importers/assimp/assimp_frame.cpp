// FBX's global settings as a change of frame. Assimp 5.2.5 keeps FBX data in the file's own
// axes and units and only reports them in the scene metadata (checked on the corpus: the root
// node stays identity for Z-up 3ds Max files and for UnitScaleFactor 100 files alike).
#include "importers/assimp/assimp_internal.h"

#include <cmath>
#include <optional>

#include <assimp/commonMetaData.h>

namespace gb::assimp_in {
namespace {

std::optional<double> number(const aiMetadata& meta, const char* key) {
  const aiMetadataEntry* entry = nullptr;
  for (unsigned i = 0; i < meta.mNumProperties && !entry; ++i)
    if (std::string(meta.mKeys[i].C_Str()) == key) entry = &meta.mValues[i];
  if (!entry || !entry->mData) return std::nullopt;
  switch (entry->mType) {
  case AI_INT32:
    return double(*static_cast<const int32_t*>(entry->mData));
  case AI_UINT64:
    return double(*static_cast<const uint64_t*>(entry->mData));
  case AI_FLOAT:
    return double(*static_cast<const float*>(entry->mData));
  case AI_DOUBLE:
    return *static_cast<const double*>(entry->mData);
  default:
    return std::nullopt;
  }
}

bool is_fbx(const aiMetadata& meta) {
  aiString format;
  return meta.Get(aiString(AI_METADATA_SOURCE_FORMAT), format) &&
         std::string(format.C_Str()).find("FBX") != std::string::npos;
}

struct Axis {
  int index = 0;
  double sign = 1.0;
};

std::optional<Axis> axis(const aiMetadata& meta, const std::string& name) {
  const std::optional<double> index = number(meta, name.c_str());
  const std::optional<double> sign = number(meta, (name + "Sign").c_str());
  if (!index || !(*index >= 0 && *index <= 2)) return std::nullopt;
  return Axis{int(*index), sign && *sign < 0 ? -1.0 : 1.0};
}

// Rows of the change of basis: the file's coord axis becomes +X, up +Y, front +Z (Maya's
// Y-up default is the identity; 3ds Max's Z up, -Y front gives (x, y, z) -> (x, z, -y)).
std::optional<glm::dmat3> axes_of(const aiMetadata& meta) {
  const std::optional<Axis> coord = axis(meta, "CoordAxis"), up = axis(meta, "UpAxis"),
                            front = axis(meta, "FrontAxis");
  if (!coord || !up || !front) return std::nullopt;
  if (coord->index == up->index || up->index == front->index || coord->index == front->index)
    return std::nullopt;
  glm::dmat3 axes(0.0); // glm: axes[column][row]
  axes[coord->index][0] = coord->sign;
  axes[up->index][1] = up->sign;
  axes[front->index][2] = front->sign;
  return axes;
}

} // namespace

Frame file_frame(Context& ctx, const aiScene& scene) {
  Frame frame;
  if (!scene.mMetaData || !is_fbx(*scene.mMetaData)) return frame;
  const aiMetadata& meta = *scene.mMetaData;
  if (const std::optional<glm::dmat3> axes = axes_of(meta)) {
    frame.axes = *axes;
    frame.mirrored = glm::determinant(*axes) < 0.0;
    if (frame.mirrored)
      ctx.warn("FBX axis system is left-handed; the model is mirrored into the scene's "
               "right-handed frame (windings turned)");
  } else {
    ctx.warn("FBX axis settings missing or inconsistent; taken as Y up, +Z front");
  }
  // UnitScaleFactor: centimetres per file unit (1 = cm, 100 = m).
  const std::optional<double> unit = number(meta, "UnitScaleFactor");
  if (unit && std::isfinite(*unit) && *unit > 0.0) {
    frame.scale = *unit / 100.0;
  } else {
    ctx.warn("FBX UnitScaleFactor missing or invalid; taken as centimetres");
    frame.scale = 0.01;
  }
  return frame;
}

glm::dmat4 to_scene(const Frame& frame, const glm::dmat4& m) {
  const glm::dmat3 linear = frame.axes * glm::dmat3(m) * glm::transpose(frame.axes);
  glm::dmat4 out(linear);
  out[3] = glm::dvec4(frame.scale * (frame.axes * glm::dvec3(m[3])), 1.0);
  return out;
}

glm::dmat4 matrix_of(const aiMatrix4x4& m) {
  glm::dmat4 out;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) out[col][row] = double(m[unsigned(row)][unsigned(col)]);
  return out;
}

} // namespace gb::assimp_in
