// The texture step of a conversion into Half-Life: every material ends with an 8-bit,
// power-of-two texture.
#pragma once

#include "core/scene.h"
#include "core/textures/palette.h"

#include <string>
#include <vector>

namespace gb {

struct TextureOptions {
  int max_size = 512; // --max-texture
  PaletteOptions palette;
};

// After it every material of the scene has an Indexed8, power-of-two image of its own or
// shared:
//  - Rgba8 images are resized (resize_to_power_of_two), multiplied by the material's
//    base_color factor (in linear light, after resizing: the same up to rounding, and cheaper)
//    and quantised (quantize_to_palette). Materials that share an image and a factor share
//    the result; a second factor on the same image makes a copy named "stem_2.ext".
//  - Materials without an image (or with an index out of range) get base_color_image, named
//    after the material.
//  - Indexed8 images already in the scene (from BMP/MDL) are left as they are, whatever
//    their size, and their materials' flags untouched.
//  - Material::flags gets kMasked when the quantiser reported transparency, and loses it
//    when it did not: index 255 is then an ordinary colour the engine would cut out.
//  - Images nobody uses are dropped. The others keep their order, each followed by its
//    copies; base-colour images come last, in material order.
// One report line per resulting image ("skin.png 300x200 -> 256x256, 211 colours, masked")
// goes to `report`. Throws gb::Error naming the image when one is malformed.
void make_textures_indexed(Scene& scene, const TextureOptions& options,
                           std::vector<std::string>* report = nullptr);

} // namespace gb
