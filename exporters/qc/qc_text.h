// The QC text of a planned project, one part per function (internal to goldbridge_export_qc).
#pragma once

#include "exporters/qc/qc_file_plan.h"

#include <string>

namespace gb::qcw {

// Shortest text that reads back as exactly `value`.
std::string format_float(float value);
// `text` in double quotes; a `"` inside (which QC cannot hold) becomes `'`.
std::string quote(const std::string& text);

void write_header(const FilePlan& plan, std::string& out);    // paths, header values, flags
void write_bodies(const FilePlan& plan, std::string& out);    // bodies, $texrendermode, skins
void write_links(const FilePlan& plan, std::string& out);     // attachments, controllers, boxes
void write_sequences(const FilePlan& plan, std::string& out); // groups and sequences

} // namespace gb::qcw
