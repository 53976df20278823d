// Change of axes and units between the Half-Life authoring frame (SMD: Z up, a character faces
// -Y, model units) and the glTF frame (Y up, faces +Z, metres); coordinates.md §5, rows
// "SMD -> glTF" and "glTF -> SMD":
//   Z-up -> Y-up: (x, y, z) -> (x, z, -y) * s      quaternion (qx, qy, qz, qw) -> (qx, qz, -qy, qw)
//   Y-up -> Z-up: (X, Y, Z) -> (X, -Z, Y) * s      quaternion (QX, QY, QZ, QW) -> (QX, -QZ, QY, QW)
// with s = scene.coordinates.metres_per_unit / target.metres_per_unit. The basis change B is a
// proper rotation (-90 degrees about X), so normals turn like positions (never scaled) and no
// triangle winding changes.
//
// Every local transform is conjugated (R' = B R B^-1, t' = B t s), so the hierarchy composes in
// the new frame: each bone's new model-space matrix is B * old * B^-1 with its translation
// scaled. What is converted:
//  - bone rest poses, every mesh's bind_pose, every animation pose (absent bones too);
//  - vertex positions (B, scaled) and normals (B only);
//  - attachments and hitboxes: they are bone-local, and a conjugated bone's local axes are
//    B-turned too, so their points get B and the scale (hitbox min/max are re-sorted per axis,
//    B being a signed axis permutation keeps boxes axis-aligned). Scaling only would put them
//    in the wrong place (an attachment in front of the face would end up below it);
//  - game.eye_position and each sequence's origin: model-space points in the scene's frame,
//    converted like vertices;
//  - game.bbox_* / cbox_* and each sequence's linear_movement: defined in engine axes
//    (scene.h) whatever the scene frame is, so they keep their axes and are only scaled;
//  - controllers' start/end are left alone (degrees for rotations; translation controllers
//    are engine-axis distances the compiler reads as given).
// Equal up axes: only the unit scale is applied. Rotations come back as Euler angles from
// core/math.h (each in [-pi, pi]); near gimbal lock the triple may differ while the rotation
// is the same.
#pragma once

#include "core/scene.h"

#include <glm/mat3x3.hpp>

namespace gb {

// The rotation taking vectors of frame `from` to frame `to` (identity when the up axes match).
glm::mat3 basis_change(UpAxis from, UpAxis to);

// Converts the whole scene to `target` and sets scene.coordinates = target. Throws gb::Error
// when either metres_per_unit is not a positive finite number.
void convert_coordinates(Scene& scene, const CoordinateSystem& target);

} // namespace gb
