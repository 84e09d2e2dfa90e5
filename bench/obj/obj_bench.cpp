// OBJ loading: glint against fast_obj, tinyobjloader and Assimp on the same
// files in one run. Every load runs in a fresh child process, so that its
// peak memory is its own; the loaders take turns (glint, then each peer,
// then glint again ...), so a change in the machine's load falls on all of
// them alike. Each figure is the median of --reps loads (of --long-reps for
// a loader whose first --long-reps loads took over --long-seconds, median);
// the ratios printed are the peers' medians over glint's, on one thread and
// on --threads, and glint's peak memory (one thread) over the peer's.
//
// Before each load the parent touches and frees --warm-mb of memory (1536
// MB, 0 = none), so that every loader starts from the same memory: in a VM
// whose balloon reports free pages to the host (virtio-balloon free page
// reporting), memory that stayed free for a few seconds is given back, and
// the next process to touch it waits for the host to fault it in again (the
// kernel's page clearing then took 0.05 to 0.33 s of system time in loads of
// the same 156 MB, by what ran before); a loader that followed one which
// had just freed a lot of memory came out faster than one that did not.
//
//   glint_bench_obj [--models DIR] [--size-mb 250] [--reps 5] [--long-reps 3] [--long-seconds 2]
//                   [--threads 2] [--keep] [--files NAME,...] [--warm-mb 1536]
//                   [--loaders glint,glint-1t,glint+mesh,fast_obj,tinyobjloader,assimp]
//
// The generated models (positions only, and v/vt/vn) are written to a new
// folder under $TMPDIR (or /tmp) at benchmark time and removed afterwards;
// --keep writes them to $TMPDIR/glint-bench-obj instead, keeps them and
// reuses the files a previous --keep run left there (whatever their size).
// fast_obj runs when the build was given GLINT_BENCH_FAST_OBJ_DIR (see
// CMakeLists.txt).

#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <tiny_obj_loader.h>

#ifdef GLINT_BENCH_HAVE_FAST_OBJ
#include <fast_obj.h>
#endif

#include <glint/io/model.h>
#include <glint/io/obj.h>

#include "obj_generator.h"

namespace {

namespace fs = std::filesystem;

// Loads `path` once with `loader`; returns a number derived from the result
// (so the work cannot be skipped), or -1 on failure.
double load_once(const std::string& loader, const std::string& path, unsigned threads) {
  if (loader == "glint" || loader == "glint-1t" || loader == "glint+mesh") {
    glint::io::ObjOptions options;
    options.threads = loader == "glint-1t" ? 1 : threads;
    glint::Result<glint::io::ObjModel> model = glint::io::read_obj(path, options);
    if (!model) {
      std::fprintf(stderr, "glint: %s\n", model.error().message().c_str());
      return -1;
    }
    double check = static_cast<double>(model->positions.size() + model->faces.corner_count());
    if (loader == "glint+mesh")
      check += static_cast<double>(glint::io::to_mesh(*model, nullptr, options.threads).indices.size());
    return check;
  }
#ifdef GLINT_BENCH_HAVE_FAST_OBJ
  if (loader == "fast_obj") {
    fastObjMesh* mesh = fast_obj_read(path.c_str());
    if (mesh == nullptr) {
      std::fprintf(stderr, "fast_obj: cannot read %s\n", path.c_str());
      return -1;
    }
    // fast_obj's arrays start with a dummy element each.
    const double check = static_cast<double>(mesh->position_count - 1 + mesh->index_count);
    fast_obj_destroy(mesh);
    return check;
  }
#endif
  if (loader == "tinyobjloader") {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const std::string folder = fs::path(path).parent_path().string() + "/";
    // Polygons kept, as glint's reader keeps them (glint triangulates in to_mesh).
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(), folder.c_str(), false)) {
      std::fprintf(stderr, "tinyobjloader: %s\n", err.c_str());
      return -1;
    }
    double check = static_cast<double>(attrib.vertices.size() / 3);
    for (const auto& s : shapes) check += static_cast<double>(s.mesh.indices.size());
    return check;
  }
  if (loader == "assimp") {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, 0);
    if (scene == nullptr) {
      std::fprintf(stderr, "assimp: %s\n", importer.GetErrorString());
      return -1;
    }
    double check = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) check += scene->mMeshes[m]->mNumVertices;
    return check;
  }
  return 0;  // "none": the child's own footprint
}

int child_main(const std::string& loader, const std::string& path, unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  const double check = load_once(loader, path, threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (check < 0) return 1;
  std::printf("%.9f %.0f\n", seconds, check);
  return 0;
}

struct Measurement {
  bool ok = false;
  double seconds = 0, check = 0;
  double peak_mb = 0;
  double cpu_seconds = 0;  // user + system time of the child
};

Measurement run_child(const std::string& self, const std::string& loader, const std::string& path, unsigned threads) {
  int pipe_fds[2];
  Measurement m;
  if (pipe(pipe_fds) != 0) return m;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    close(pipe_fds[0]);
    const std::string threads_text = std::to_string(threads);
    execl(self.c_str(), self.c_str(), "--child", loader.c_str(), path.c_str(), threads_text.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipe_fds[1]);
  std::string output;
  char buffer[256];
  ssize_t n;
  while ((n = read(pipe_fds[0], buffer, sizeof buffer)) > 0) output.append(buffer, static_cast<std::size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
      std::sscanf(output.c_str(), "%lf %lf", &m.seconds, &m.check) == 2) {
    m.ok = true;
    m.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
    const auto seconds = [](const timeval& t) {
      return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    m.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  }
  return m;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0 : (n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

// A loader's loads of one file, summarised.
struct Summary {
  bool ok = false;
  std::size_t runs = 0;
  double seconds = 0, cpu_seconds = 0;  // medians
  double peak_mb = 0;                   // the largest of the runs
};

Summary summarise(const std::vector<Measurement>& runs) {
  Summary s;
  std::vector<double> seconds, cpu;
  for (const Measurement& m : runs) {
    if (!m.ok) return s;
    seconds.push_back(m.seconds);
    cpu.push_back(m.cpu_seconds);
    s.peak_mb = std::max(s.peak_mb, m.peak_mb);
  }
  s.ok = !runs.empty();
  s.runs = runs.size();
  s.seconds = median(seconds);
  s.cpu_seconds = median(cpu);
  return s;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (comma > start) items.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return items;
}

void warm_cache(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::vector<char> buffer(1 << 20);
  while (std::fread(buffer.data(), 1, buffer.size(), f) > 0) {}
  std::fclose(f);
}

// Touches `bytes` of fresh memory and frees it: the pages a following
// process is given first are then ones the host has backed (see the top).
void warm_memory(std::size_t bytes) {
  if (bytes == 0) return;
  void* mapped = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED) return;
  madvise(mapped, bytes, MADV_HUGEPAGE);
  auto* bytes_of = static_cast<volatile char*>(mapped);
  for (std::size_t i = 0; i < bytes; i += 4096) bytes_of[i] = 1;
  munmap(mapped, bytes);
}

double load_average() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1;
}

bool is_glint(const std::string& loader) { return loader.rfind("glint", 0) == 0; }

}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::strcmp(argv[1], "--child") == 0) {
    return child_main(argv[2], argv[3], static_cast<unsigned>(std::atoi(argv[4])));
  }
  std::string models = std::string(GLINT_SOURCE_DIR) + "/../shared/models";
  double size_mb = 250, long_seconds = 2.0, warm_mb = 1536;
  int reps = 5, long_reps = 3;
  unsigned threads = 2;
  bool keep = false;
  std::string loader_list = "glint,glint-1t,glint+mesh,tinyobjloader,assimp";
#ifdef GLINT_BENCH_HAVE_FAST_OBJ
  loader_list = "glint,glint-1t,glint+mesh,fast_obj,tinyobjloader,assimp";
#endif
  std::string file_filter;  // empty: every file; else a comma-separated list of parts of labels
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--models" && i + 1 < argc)
      models = argv[++i];
    else if (arg == "--size-mb" && i + 1 < argc)
      size_mb = std::atof(argv[++i]);
    else if (arg == "--reps" && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--long-reps" && i + 1 < argc)
      long_reps = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--long-seconds" && i + 1 < argc)
      long_seconds = std::atof(argv[++i]);
    else if (arg == "--threads" && i + 1 < argc)
      threads = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (arg == "--warm-mb" && i + 1 < argc)
      warm_mb = std::max(0.0, std::atof(argv[++i]));
    else if (arg == "--keep")
      keep = true;
    else if (arg == "--loaders" && i + 1 < argc)
      loader_list = argv[++i];
    else if (arg == "--files" && i + 1 < argc)
      file_filter = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: %s [--models DIR] [--size-mb 250] [--reps 5] [--long-reps 3] [--long-seconds 2]\n"
                   "       [--threads 2] [--keep] [--files positions,v/vt/vn,...] [--warm-mb 1536]\n"
                   "       [--loaders %s]\n",
                   argv[0], loader_list.c_str());
      return 2;
    }
  }
  const std::string self = fs::canonical("/proc/self/exe").string();
  const char* tmp = std::getenv("TMPDIR");
  const fs::path tmp_dir = tmp != nullptr && *tmp != '\0' ? tmp : "/tmp";

  std::vector<std::pair<std::string, std::string>> files;  // label, path
  for (const char* name :
       {"stanford-bunny/stanford-bunny.obj", "spot/spot.obj", "suzanne/suzanne.obj", "cornell_box/cornell_box.obj"}) {
    if (fs::exists(models + "/" + name)) files.emplace_back(fs::path(name).filename().string(), models + "/" + name);
  }
  fs::path generated_dir;
  if (size_mb > 0) {
    if (keep) {
      generated_dir = tmp_dir / "glint-bench-obj";
      fs::create_directories(generated_dir);
    } else {
      std::string pattern = (tmp_dir / "glint-bench-obj-XXXXXX").string();
      if (mkdtemp(pattern.data()) == nullptr) {
        std::perror(pattern.c_str());
        return 1;
      }
      generated_dir = pattern;
    }
    for (const auto kind : {glint::bench::GridKind::positions, glint::bench::GridKind::full}) {
      const bool full = kind == glint::bench::GridKind::full;
      const std::string path = (generated_dir / (full ? "full.obj" : "positions.obj")).string();
      if (!(keep && fs::exists(path))) {
        std::fprintf(stderr, "generating %s (%.0f MB)...\n", path.c_str(), size_mb);
        if (!glint::bench::write_grid_obj(path, size_mb, kind)) {
          std::perror(path.c_str());
          return 1;
        }
      }
      files.emplace_back(full ? "generated v/vt/vn" : "generated positions", path);
    }
  }
  const Measurement baseline = run_child(self, "none", "", threads);
  std::printf(
      "loaders: glint (read_obj, %u threads), glint-1t (1 thread), glint+mesh (read_obj + to_mesh, %u threads),\n"
      "         fast_obj (fast_obj_read), tinyobjloader (LoadObj, no triangulation),\n"
      "         assimp (ReadFile, no post-processing)\n",
      threads, threads);
  std::printf(
      "seconds = median of %d loads (%d for a loader whose first ones took over %.1f s), each in its own child,\n"
      "the loaders taking turns; wall clock, warm page cache; CPU s = the child's user + system time;\n"
      "peak = the largest peak RSS of its children (an idle child: %.1f MB); load = 1-minute load average;\n"
      "%.0f MB of memory touched and freed before each load\n\n",
      reps, long_reps, long_seconds, baseline.peak_mb, warm_mb);
  const std::vector<std::string> loaders = split_list(loader_list);
  const std::vector<std::string> wanted = split_list(file_filter);
  for (const auto& [label, path] : files) {
    if (!wanted.empty() && std::none_of(wanted.begin(), wanted.end(),
                                        [&](const std::string& w) { return label.find(w) != std::string::npos; })) {
      continue;
    }
    const double mb = static_cast<double>(fs::file_size(path)) / 1e6;
    warm_cache(path);
    const double load_before = load_average();
    std::map<std::string, std::vector<Measurement>> runs;
    for (int r = 0; r < reps; ++r) {
      for (const std::string& loader : loaders) {
        std::vector<Measurement>& done = runs[loader];
        if (!done.empty() && !done.front().ok) continue;
        if (r >= long_reps && summarise(done).seconds > long_seconds) continue;
        warm_memory(static_cast<std::size_t>(warm_mb * 1e6));
        done.push_back(run_child(self, loader, path, threads));
      }
    }
    const double load_after = load_average();
    std::printf("%s, %.2f MB (load %.1f before, %.1f after)\n", label.c_str(), mb, load_before, load_after);
    std::printf("  %-14s %5s %9s %9s %9s %9s  %s\n", "loader", "runs", "seconds", "MB/s", "CPU s", "peak MB",
                "its time over glint-1t's / over glint's; glint-1t's peak over its");
    const Summary glint = summarise(runs["glint"]), glint_1t = summarise(runs["glint-1t"]);
    for (const std::string& loader : loaders) {
      const Summary s = summarise(runs[loader]);
      if (!s.ok) {
        std::printf("  %-14s failed\n", loader.c_str());
        continue;
      }
      std::printf("  %-14s %5zu %9.4f %9.1f %9.4f %9.1f", loader.c_str(), s.runs, s.seconds, mb / s.seconds,
                  s.cpu_seconds, s.peak_mb);
      if (!is_glint(loader)) {
        if (glint_1t.ok) std::printf("  %.2fx", s.seconds / glint_1t.seconds);
        if (glint.ok) std::printf(" / %.2fx", s.seconds / glint.seconds);
        if (glint_1t.ok) std::printf("; %.2fx the memory", glint_1t.peak_mb / s.peak_mb);
      }
      std::printf("\n");
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  if (!keep && !generated_dir.empty()) fs::remove_all(generated_dir);
  return 0;
}
