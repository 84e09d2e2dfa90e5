#pragma once
// Whole-file reads, and output writes that never leave a half-written file:
//
// - a regular file (or a new one) is written to a temporary file beside it,
//   which replaces it only once complete and on the disk; the replaced file's
//   mode and owner carry over, and a file with more than one hard link is
//   rewritten in place (once the new content is complete), so that every
//   name keeps sharing it;
// - a symbolic link is followed: its target is written, the link stays;
// - a device, FIFO or socket, and "-" (standard output), are written
//   directly: they are streams, not files to replace;
// - a file the user could not write is refused, not replaced; for root, who
//   may write anything, that is a file with no write permission bit at all.
//
// Errors name the path and the cause ("out.png: no space left on device").

#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include <glint/core/result.h>

namespace glint {

// Checks that `path` could be written as an output, creating nothing: its
// folder exists and is writable, and it is not a folder or a read-only file.
Status check_output_path(const std::string& path);

// Writes through `writer`, which gets an open FILE*, as the header describes.
// While an OutputSet is open, the write joins it instead (see below).
Status write_file_atomically(const std::string& path, const std::function<Status(std::FILE*)>& writer);

Status write_text_file(const std::string& path, const std::string& text);

// All of a run's outputs, written all or none. Open one before the work
// starts and add every output path (each is checked and its temporary file
// created then, so that a bad path fails before any work); every
// write_file_atomically of the process until commit() is held back in its
// temporary file, whatever module writes it, and commit() puts them all in
// place. An OutputSet destroyed uncommitted removes its temporary files. A
// set opened while another is open joins it: its paths are the outer set's,
// and the outer set commits them (a writer of several files, such as an OBJ
// with its MTL, opens one of its own).
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Reserves `path`; naming the same file twice is an error.
  Status add(const std::string& path);
  // Puts every written output in place: in-place rewrites and streams first,
  // then the renames, which cannot run out of space.
  Status commit();

  struct State;

 private:
  std::unique_ptr<State> state_;  // null when this set joined an open one
  State* joined_ = nullptr;
};

// Removes every temporary output file of the process and keeps any more
// from being created; a program calls it when a signal ends it. It takes a
// lock, so call it from a thread that waits for signals (sigwait), not from
// an asynchronous signal handler.
void remove_temporary_files();

// Reads a whole file, refusing files larger than max_bytes.
Result<std::string> read_file(const std::string& path, std::size_t max_bytes = std::size_t{1} << 32);

// "line:column" (both from 1) of a byte offset in text.
std::string line_column(const std::string& text, std::size_t offset);

// strerror's text for an errno value, in lower case ("no space left on device").
std::string errno_text(int error_number);

}  // namespace glint
