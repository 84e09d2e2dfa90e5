#include <glint/core/input_file.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <glint/core/text.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace glint {
namespace {

std::string open_failure(int error) {
  switch (error) {
    case ENOENT:
    case ENOTDIR: return "cannot open: no such file";
    case EACCES:
    case EPERM: return "cannot open: permission denied";
    default: return std::string("cannot open: ") + std::strerror(error);
  }
}

}  // namespace

Result<InputFile> open_regular_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return make_error(open_failure(errno), path);
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    const bool directory = S_ISDIR(info.st_mode);
    ::close(fd);
    return make_error(
        directory ? "is a directory, not a file" : "cannot open: not a regular file (a device, pipe or socket)", path);
  }
  const int flags = ::fcntl(fd, F_GETFL);
  std::FILE* file = flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 ? nullptr : ::fdopen(fd, "rb");
  if (file == nullptr) {
    const int error = errno;
    ::close(fd);
    return make_error(open_failure(error), path);
  }
  return InputFile(file);
}

Status check_regular_file(const std::string& path) {
  auto file = open_regular_file(path);
  if (!file) return file.error();
  return {};
}

bool is_inside_folder(const std::string& path, const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  const fs::path root = fs::weakly_canonical(fs::absolute(folder.empty() ? "." : folder, ec), ec);
  if (ec) return false;
  const fs::path relative = target.lexically_relative(root);
  return !relative.empty() && *relative.begin() != "..";
}

std::string outside_confinement(const std::string& root, const std::string& own_folder,
                                const std::string& own_folder_name) {
  namespace fs = std::filesystem;
  std::error_code ec, own_ec;
  const fs::path root_path = fs::weakly_canonical(fs::absolute(root.empty() ? "." : root, ec), ec);
  const fs::path own_path = fs::weakly_canonical(fs::absolute(own_folder.empty() ? "." : own_folder, own_ec), own_ec);
  const std::string folder =
      !ec && !own_ec && root_path == own_path ? own_folder_name : "the folder '" + quoted_excerpt(root, 1000) + "'";
  return "is outside " + folder + "; refused (reading is confined to it)";
}

}  // namespace glint
