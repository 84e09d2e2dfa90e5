#include <glint/core/file.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <unistd.h>

#include <glint/core/input_file.h>

namespace glint {
namespace {

std::string system_error_text() { return std::strerror(errno); }

std::string temporary_name_beside(const std::string& path) {
  std::random_device entropy;
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".tmp%08x", static_cast<unsigned>(entropy()));
  return path + suffix;
}

}  // namespace

Status write_file_atomically(const std::string& path, const std::function<Status(std::FILE*)>& writer) {
  const std::string temporary = temporary_name_beside(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) return make_error("cannot write: " + system_error_text(), path);

  Status status = writer(file);
  bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (status && !(flushed && closed)) status = make_error("cannot write: " + system_error_text(), path);
  if (status && std::rename(temporary.c_str(), path.c_str()) != 0)
    status = make_error("cannot write: " + system_error_text(), path);
  if (!status) std::remove(temporary.c_str());
  return status;
}

Status write_text_file(const std::string& path, const std::string& text) {
  return write_file_atomically(path, [&](std::FILE* file) -> Status {
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size())
      return make_error("cannot write: " + system_error_text(), path);
    return {};
  });
}

Result<std::string> read_file(const std::string& path, std::size_t max_bytes) {
  auto opened = open_regular_file(path);
  if (!opened) return opened.error();
  std::FILE* file = opened->release();
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    if (text.size() + got > max_bytes) {
      std::fclose(file);
      return make_error("file is larger than the limit of " + std::to_string(max_bytes) + " bytes", path);
    }
    text.append(buffer, got);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return make_error("cannot read: " + system_error_text(), path);
  return text;
}

std::string line_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace glint
