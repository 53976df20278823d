// Whether a file a model refers to (a glTF image or buffer, an OBJ .mtl, a texture) lies in
// the model's own folder tree. A model from the web must not pull local files (../secret,
// /home/user, /etc/passwd) into a model someone will share, so readers refuse references
// outside it unless the user says --allow-outside-files. QC files are build scripts and keep
// studiomdl's freedom ($cd, $cdtexture, ..).
#pragma once

#include <filesystem>
#include <string>

namespace gb {

// True when `file`, with every link resolved (a link inside the folder that points out counts
// as outside), lies in `folder` (resolved too) or below it.
bool lies_inside(const std::filesystem::path& file, const std::filesystem::path& folder);

// The words every reader uses for a refused reference, e.g. "'../x.png' lies outside the
// input's folder and was not read (--allow-outside-files reads it)".
std::string outside_reference_text(const std::string& reference);

} // namespace gb
