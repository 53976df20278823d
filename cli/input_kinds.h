// The kind of every file goldbridge reads, told from its first bytes before its size and the
// rest of it (core/files.h set_kind_check): a model given by the user, the SMDs, BMPs and
// includes of a QC, the buffers and images of a glTF, the textures of an OBJ or FBX.
#pragma once

namespace gb::cli {

// Installs the checks for .mdl, .smd, .glb, .gltf, .bmp, .fbx, .qc, .qci, .obj, .mtl, .png,
// .jpg, .jpeg and .tga. Idempotent; call before any thread reads.
void install_input_kind_checks();

} // namespace gb::cli
