#include "cli/batch_index.h"

#include "cli/batch_progress.h"
#include "cli/batch_report.h"
#include "core/strings.h"

#include <algorithm>
#include <cstdio>

namespace gb::cli {

namespace {

// Text for HTML: markup characters escaped, control bytes as \xHH, bad UTF-8 replaced.
std::string html_text(const std::string& raw) {
  const std::string text = replace_invalid_utf8(escape_control_characters(raw));
  std::string out;
  for (char c : text) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

// A relative URL of a '/'-separated path: every byte but unreserved ones and '/' escaped, so
// that names with spaces, '#', '?' or '%' still point at their file.
std::string url_of(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string url;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      url += char(c);
    } else {
      url += '%';
      url += hex[c >> 4];
      url += hex[c & 15];
    }
  }
  return url;
}

const char* kHead = R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>goldbridge batch</title>
<style>
body { font: 14px sans-serif; margin: 1em; }
table { border-collapse: collapse; }
td, th { border: 1px solid #ccc; padding: 4px 8px; vertical-align: top; text-align: left; }
tr.failed { background: #fdd; } tr.skipped, tr.interrupted { background: #eee; }
td.n { text-align: right; } img { width: 128px; height: 128px; background: #404040; }
ul { margin: 0; padding-left: 1.2em; }
</style></head><body>
)";

// Written by the page itself once everything has loaded: how many thumbnails the browser
// could show (a missing or damaged PNG has natural width 0), and a mark on each.
const char* kCheckScript = R"(<script>
window.addEventListener("load", function () {
  var images = document.querySelectorAll("img.preview"), loaded = 0;
  images.forEach(function (img) {
    var ok = img.complete && img.naturalWidth > 0;
    if (ok) loaded++;
    img.setAttribute("data-loaded", ok ? "yes" : "no");
    img.setAttribute("data-natural-width", String(img.naturalWidth));
  });
  var line = document.getElementById("thumbnails");
  line.textContent = loaded + " of " + images.length + " thumbnails shown";
  line.setAttribute("data-loaded", String(loaded));
  line.setAttribute("data-total", String(images.length));
});
</script>
)";

std::string row(const BatchItem& item) {
  const char* status = status_name(item.status);
  std::string html = "<tr class=\"" + std::string(status) + "\"><td>" + status + "</td><td>" +
                     html_text(item.input) + "</td><td class=\"reason\">" + html_text(item.reason) +
                     "</td>";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.2f", item.seconds);
  html += "<td class=\"n\">" + std::string(seconds) + "</td>";
  const bool counted = !item.preview.empty();
  for (size_t n : {item.bones, item.triangles, item.sequences, item.textures})
    html += "<td class=\"n\">" + (counted ? std::to_string(n) : std::string()) + "</td>";
  html += "<td><ul>";
  for (const std::string& warning : item.warnings) html += "<li>" + html_text(warning) + "</li>";
  html += "</ul></td><td>";
  if (!item.preview.empty())
    html += "<img class=\"preview\" src=\"" + url_of(item.preview) + "\" alt=\"" +
            html_text(item.output) + "\">";
  return html + "</td></tr>\n";
}

} // namespace

std::string index_html(const std::vector<BatchItem>& items, const std::filesystem::path& in_dir,
                       double seconds) {
  std::vector<const BatchItem*> order;
  for (const BatchItem& item : items)
    if (item.status == BatchStatus::failed) order.push_back(&item);
  for (const BatchItem& item : items)
    if (item.status != BatchStatus::failed) order.push_back(&item);
  std::string html = kHead;
  html += "<h1>" + html_text(in_dir.string()) + "</h1>\n<p>" +
          html_text(summary_head(items, seconds)) +
          "</p>\n<p id=\"thumbnails\"></p>\n<table>\n<tr><th>status</th><th>input</th>"
          "<th>reason</th><th>seconds</th><th>bones</th><th>triangles</th><th>sequences</th>"
          "<th>textures</th><th>warnings</th><th>preview</th></tr>\n";
  for (const BatchItem* item : order) html += row(*item);
  return html + "</table>\n" + kCheckScript + "</body></html>\n";
}

} // namespace gb::cli
