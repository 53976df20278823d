// What `goldbridge convert MODEL.mdl OUT.glb` does (read_mdl, mdl_to_scene, write_gltf with
// the default options), without the command line and the libraries the other commands bring.
//
//   convert_pipeline MODEL.mdl OUT.glb

#include "core/error.h"
#include "core/file_source.h"
#include "exporters/gltf/gltf_writer.h"
#include "importers/mdl/mdl_reader.h"
#include "importers/mdl/mdl_to_scene.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: convert_pipeline MODEL.mdl OUT.glb\n");
    return 2;
  }
  try {
    const gb::Scene scene = gb::mdl_to_scene(gb::read_mdl(argv[1], gb::DiskFileSource()));
    gb::write_gltf(scene, argv[2], gb::GltfWriteOptions{});
  } catch (const gb::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
