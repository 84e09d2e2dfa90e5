#include <glint/core/file.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <set>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glint/core/input_file.h>

namespace glint {
namespace {

// The temporary files that exist now, so that a signal can remove them. They
// are created, renamed and removed under the lock, so none escapes a
// remove_temporary_files() that runs meanwhile.
struct TemporaryFiles {
  std::mutex lock;
  std::set<std::string> paths;
  bool closed = false;  // after remove_temporary_files(): no new ones
};

TemporaryFiles& temporary_files() {
  static auto* files = new TemporaryFiles;  // never destroyed: a signal may come while the program exits
  return *files;
}

enum class TargetKind { absent, regular, stream, standard_output };

struct Target {
  std::string path;      // as named, for messages
  std::string resolved;  // after following symbolic links: the file written
  TargetKind kind = TargetKind::absent;
  struct stat existing {};
};

std::string parent_folder(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

Result<std::string> follow_links(const std::string& path) {
  std::string current = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current;
    char buffer[PATH_MAX];
    const ssize_t length = ::readlink(current.c_str(), buffer, sizeof buffer);
    if (length < 0 || static_cast<std::size_t>(length) == sizeof buffer)
      return make_error("cannot read the symbolic link: " + errno_text(errno), path);
    const std::string target(buffer, static_cast<std::size_t>(length));
    current = target.front() == '/' ? target : (std::filesystem::path(parent_folder(current)) / target).string();
  }
  return make_error("too many levels of symbolic links", path);
}

// Root may write any file, so for root a file without any write bit is the
// one a user means to keep.
bool writable_by_user(const Target& target) {
  if (::geteuid() == 0) return (target.existing.st_mode & 0222) != 0;
  return ::access(target.resolved.c_str(), W_OK) == 0;
}

Result<Target> inspect(const std::string& path) {
  Target target;
  target.path = path;
  if (path.empty()) return make_error("the output file name is empty");
  if (path == "-") {
    target.kind = TargetKind::standard_output;
    return target;
  }
  auto resolved = follow_links(path);
  if (!resolved) return resolved.error();
  target.resolved = *resolved;
  if (::stat(target.resolved.c_str(), &target.existing) == 0) {
    if (S_ISDIR(target.existing.st_mode)) return make_error("is a folder, not a file", path);
    if (!S_ISREG(target.existing.st_mode)) {
      target.kind = TargetKind::stream;
      return target;
    }
    target.kind = TargetKind::regular;
    if (!writable_by_user(target))
      return make_error("is read-only; glint does not replace a file without write permission", path);
  } else if (errno != ENOENT) {
    return make_error(errno_text(errno), path);
  }
  const std::string folder = parent_folder(target.resolved);
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) return make_error("no folder " + folder + ": " + errno_text(errno), path);
  if (!S_ISDIR(info.st_mode)) return make_error(folder + " is not a folder", path);
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return make_error("cannot create files in " + folder + ": " + errno_text(errno), path);
  return target;
}

// Only root may give a file away; others may still keep its group.
void keep_owner(int fd, const struct stat& existing) {
  if (::fchown(fd, existing.st_uid, existing.st_gid) == 0) return;
  if (::fchown(fd, static_cast<uid_t>(-1), existing.st_gid) == 0) return;
}

// An output being written: regular targets through a temporary file beside
// them; streams directly, or through `held` until an OutputSet commits.
struct Pending {
  Target target;
  std::string temporary;
  std::FILE* held = nullptr;
  bool written = false;
};

Status create_temporary(Pending& pending) {
  const Target& target = pending.target;
  std::random_device entropy;
  TemporaryFiles& files = temporary_files();
  const std::lock_guard guard(files.lock);
  if (files.closed) return make_error("not written: the program is stopping", target.path);
  for (int attempt = 0; attempt < 64; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp%08x", static_cast<unsigned>(entropy()));
    const std::string name = target.resolved + suffix;
    // A new file gets the usual 0666 less the umask; a replaced one its own mode, set below.
    const mode_t mode = target.kind == TargetKind::regular ? 0600 : 0666;
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd < 0 && errno == EEXIST) continue;
    if (fd < 0) return make_error("cannot create a temporary file beside it: " + errno_text(errno), target.path);
    files.paths.insert(name);
    pending.temporary = name;
    Status status;
    if (target.kind == TargetKind::regular) {
      keep_owner(fd, target.existing);
      if (::fchmod(fd, target.existing.st_mode & 07777) != 0) status = make_error(errno_text(errno), target.path);
    }
    ::close(fd);
    return status;
  }
  return make_error("cannot create a temporary file beside it: every name tried is taken", target.path);
}

Result<Pending> reserve(const std::string& path) {
  auto target = inspect(path);
  if (!target) return target.error();
  Pending pending;
  pending.target = std::move(*target);
  if (pending.target.kind == TargetKind::absent || pending.target.kind == TargetKind::regular)
    GLINT_TRY(create_temporary(pending));
  return pending;
}

void discard(Pending& pending) {
  if (pending.held != nullptr) std::fclose(pending.held);
  pending.held = nullptr;
  if (pending.temporary.empty()) return;
  TemporaryFiles& files = temporary_files();
  const std::lock_guard guard(files.lock);
  if (files.paths.erase(pending.temporary) > 0) ::unlink(pending.temporary.c_str());
  pending.temporary.clear();
}

// Runs the writer and flushes, reporting the system's cause of a failed write.
Status write_through(std::FILE* file, const std::string& path, const std::function<Status(std::FILE*)>& writer,
                     bool sync) {
  errno = 0;
  Status status = writer(file);
  if (!status && std::ferror(file) != 0 && errno != 0) status = make_error(errno_text(errno), path);
  if (status && std::fflush(file) != 0) status = make_error(errno_text(errno), path);
  if (status && sync && ::fsync(::fileno(file)) != 0) status = make_error(errno_text(errno), path);
  return status;
}

Status close_after(std::FILE* file, const std::string& path, Status status) {
  if (std::fclose(file) != 0 && status) return make_error(errno_text(errno), path);
  return status;
}

Result<int> open_stream(const Target& target) {
  const int fd = target.kind == TargetKind::standard_output ? ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0)
                                                            : ::open(target.resolved.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return make_error("cannot write: " + errno_text(errno), target.path);
  return fd;
}

Status write_pending(Pending& pending, const std::function<Status(std::FILE*)>& writer, bool hold_streams) {
  const Target& target = pending.target;
  if (!pending.temporary.empty()) {
    const int fd = ::open(pending.temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) return make_error("cannot write the temporary file: " + errno_text(errno), target.path);
    std::FILE* file = ::fdopen(fd, "wb");
    if (file == nullptr) {
      ::close(fd);
      return make_error(errno_text(errno), target.path);
    }
    return close_after(file, target.path, write_through(file, target.path, writer, true));
  }
  if (hold_streams) {
    pending.held = std::tmpfile();
    if (pending.held == nullptr) return make_error("cannot hold the output back: " + errno_text(errno), target.path);
    return write_through(pending.held, target.path, writer, false);
  }
  auto fd = open_stream(target);
  if (!fd) return fd.error();
  std::FILE* file = ::fdopen(*fd, "wb");
  if (file == nullptr) {
    ::close(*fd);
    return make_error(errno_text(errno), target.path);
  }
  return close_after(file, target.path, write_through(file, target.path, writer, false));
}

Status copy_all(int from, int to, const std::string& path) {
  if (::lseek(from, 0, SEEK_SET) != 0) return make_error(errno_text(errno), path);
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(from, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return make_error(errno_text(errno), path);
    if (got == 0) return {};
    for (ssize_t done = 0; done < got;) {
      const ssize_t put = ::write(to, buffer + done, static_cast<std::size_t>(got - done));
      if (put < 0 && errno == EINTR) continue;
      if (put < 0) return make_error(errno_text(errno), path);
      done += put;
    }
  }
}

// Rewrites a hard-linked file in place from its complete temporary file,
// claiming the space first so that a full disk fails before any byte changes.
Status rewrite_in_place(const Pending& pending) {
  const std::string& path = pending.target.path;
  const int from = ::open(pending.temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (from < 0) return make_error(errno_text(errno), path);
  const int to = ::open(pending.target.resolved.c_str(), O_WRONLY | O_CLOEXEC);
  Status status;
  struct stat info {};
  if (to < 0 || ::fstat(from, &info) != 0) {
    status = make_error("cannot write: " + errno_text(errno), path);
  } else if (const int claimed = ::posix_fallocate(to, 0, info.st_size);
             claimed != 0 && claimed != EOPNOTSUPP && claimed != EINVAL) {
    status = make_error(errno_text(claimed), path);
  } else {
    status = copy_all(from, to, path);
    if (status && ::ftruncate(to, info.st_size) != 0) status = make_error(errno_text(errno), path);
    if (status && ::fsync(to) != 0) status = make_error(errno_text(errno), path);
  }
  if (to >= 0 && ::close(to) != 0 && status) status = make_error(errno_text(errno), path);
  ::close(from);
  return status;
}

Status write_held(Pending& pending) {
  auto fd = open_stream(pending.target);
  if (!fd) return fd.error();
  Status status = copy_all(::fileno(pending.held), *fd, pending.target.path);
  if (::close(*fd) != 0 && status) status = make_error(errno_text(errno), pending.target.path);
  std::fclose(pending.held);
  pending.held = nullptr;
  return status;
}

bool is_in_place(const Pending& pending) {
  return pending.target.kind == TargetKind::regular && pending.target.existing.st_nlink > 1;
}

// Puts a written output in place; afterwards nothing of it is left to discard.
Status commit_pending(Pending& pending) {
  if (pending.temporary.empty()) return pending.held != nullptr ? write_held(pending) : Status{};
  TemporaryFiles& files = temporary_files();
  const std::lock_guard guard(files.lock);
  if (files.paths.count(pending.temporary) == 0)
    return make_error("not written: the program is stopping", pending.target.path);
  Status status;
  if (is_in_place(pending)) {
    status = rewrite_in_place(pending);
    ::unlink(pending.temporary.c_str());
  } else if (std::rename(pending.temporary.c_str(), pending.target.resolved.c_str()) != 0) {
    status = make_error("cannot write: " + errno_text(errno), pending.target.path);
    ::unlink(pending.temporary.c_str());
  }
  files.paths.erase(pending.temporary);
  pending.temporary.clear();
  return status;
}

// The same file however it is named: "-", or the absolute path after links.
std::string identity(const Target& target) {
  if (target.kind == TargetKind::standard_output) return "-";
  return std::filesystem::absolute(target.resolved).lexically_normal().string();
}

}  // namespace

struct OutputSet::State {
  std::mutex lock;
  std::vector<Pending> outputs;
  bool committed = false;

  Pending* find(const std::string& path) {
    auto target = inspect_identity(path);
    for (Pending& pending : outputs)
      if (identity(pending.target) == target) return &pending;
    return nullptr;
  }

  static std::string inspect_identity(const std::string& path) {
    if (path == "-") return path;
    auto resolved = follow_links(path);
    Target target;
    target.resolved = resolved ? *resolved : path;
    return identity(target);
  }

  Status add(const std::string& path) {
    if (find(path) != nullptr) return make_error("is named twice as an output", path);
    auto pending = reserve(path);
    if (!pending) return pending.error();
    outputs.push_back(std::move(*pending));
    return {};
  }

  Status write(const std::string& path, const std::function<Status(std::FILE*)>& writer) {
    const std::lock_guard guard(lock);
    Pending* pending = find(path);
    if (pending == nullptr) {
      GLINT_TRY(add(path));
      pending = &outputs.back();
    }
    if (pending->written) return make_error("is written twice in one run", path);
    Status status = write_pending(*pending, writer, true);
    pending->written = status.ok();
    return status;
  }
};

namespace {
std::atomic<OutputSet::State*> open_set{nullptr};
}  // namespace

OutputSet::OutputSet() : state_(std::make_unique<State>()) {
  OutputSet::State* open = nullptr;
  if (!open_set.compare_exchange_strong(open, state_.get())) {
    joined_ = open;
    state_.reset();
  }
}

OutputSet::~OutputSet() {
  if (!state_) return;
  OutputSet::State* mine = state_.get();
  open_set.compare_exchange_strong(mine, nullptr);
  for (Pending& pending : state_->outputs) discard(pending);
}

Status OutputSet::add(const std::string& path) {
  State& state = state_ ? *state_ : *joined_;
  const std::lock_guard guard(state.lock);
  return state.add(path);
}

Status OutputSet::commit() {
  if (!state_) return {};
  const std::lock_guard guard(state_->lock);
  OutputSet::State* mine = state_.get();
  open_set.compare_exchange_strong(mine, nullptr);
  for (Pending& pending : state_->outputs)
    if (!pending.written) discard(pending);
  // Rewrites in place and streams can still fail (a full disk); renames cannot.
  for (bool renames : {false, true})
    for (Pending& pending : state_->outputs) {
      const bool renamed = !pending.temporary.empty() && !is_in_place(pending);
      if (pending.written && renamed == renames) {
        GLINT_TRY(commit_pending(pending));
        pending.written = false;
      }
    }
  return {};
}

void remove_temporary_files() {
  TemporaryFiles& files = temporary_files();
  const std::lock_guard guard(files.lock);
  files.closed = true;
  for (const std::string& path : files.paths) ::unlink(path.c_str());
  files.paths.clear();
}

Status check_output_path(const std::string& path) {
  auto target = inspect(path);
  if (!target) return target.error();
  return {};
}

Status write_file_atomically(const std::string& path, const std::function<Status(std::FILE*)>& writer) {
  if (OutputSet::State* set = open_set.load()) return set->write(path, writer);
  auto pending = reserve(path);
  if (!pending) return pending.error();
  Status status = write_pending(*pending, writer, false);
  if (status) status = commit_pending(*pending);
  discard(*pending);
  return status;
}

Status write_text_file(const std::string& path, const std::string& text) {
  return write_file_atomically(path, [&](std::FILE* file) -> Status {
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size()) return make_error(errno_text(errno), path);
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
  if (failed) return make_error("cannot read: " + errno_text(errno), path);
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

std::string errno_text(int error_number) {
  std::string text = std::strerror(error_number);
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

}  // namespace glint
