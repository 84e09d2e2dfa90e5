#pragma once
// Opening the files a user's input names: only regular files (a device such
// as /dev/zero, a pipe or a socket is refused before a byte is read, and a
// FIFO never blocks the open), with the cause of a failure in words, and the
// test behind --confine: whether a path stays inside a folder.

#include <cstdio>
#include <memory>
#include <string>

#include <glint/core/result.h>

namespace glint {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using InputFile = std::unique_ptr<std::FILE, FileCloser>;

// Opens `path` for reading in binary mode. Errors, located at the path:
// "cannot open: no such file", "cannot open: permission denied", "is a
// directory, not a file", "cannot open: not a regular file (a device, pipe or
// socket)", or "cannot open: " and the system's words.
Result<InputFile> open_regular_file(const std::string& path);

// The same checks without keeping the file open.
Status check_regular_file(const std::string& path);

// Whether `path` lies inside `folder` (or is it) once both are made absolute
// and their "..", "." and symbolic links are resolved: a link inside the
// folder that points out of it is outside.
bool is_inside_folder(const std::string& path, const std::string& folder);

// The end of the message refusing a file outside the folder reading is
// confined to: "is outside the model's folder; refused (reading is confined
// to it)" when `root` is `own_folder` (that of the file naming it, called
// `own_folder_name` here), else "is outside the folder 'ROOT'; refused (...)".
std::string outside_confinement(const std::string& root, const std::string& own_folder,
                                const std::string& own_folder_name);

}  // namespace glint
