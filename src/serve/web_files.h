#pragma once
// The web app's files (src/serve/web), compiled into the library by
// embed_web.cmake so that the server needs nothing installed beside it.

#include <span>
#include <string_view>

namespace glint::serve {

struct WebFile {
  std::string_view name;  // "index.html", "explorer.js": the path under web/
  std::string_view content;
};

std::span<const WebFile> web_files();

}  // namespace glint::serve
