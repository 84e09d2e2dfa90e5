// OBJ loading: glint against tinyobjloader and Assimp on the same files in
// one run, printing throughput (MB/s, best of N loads, warm page cache),
// peak resident memory and the ratios. Each loader runs in a fresh child
// process so that its peak memory is its own.
//
//   glint_bench_obj [--models DIR] [--size-mb 250] [--reps 3] [--threads 2] [--keep]
//                   [--loaders glint,glint-1t,glint+mesh,tinyobjloader,assimp] [--files NAME,...]
//
// The generated models (positions only, and v/vt/vn) are written to /tmp at
// benchmark time and removed afterwards unless --keep is given (which also
// reuses the files a previous --keep run left, whatever their size).

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <tiny_obj_loader.h>

#include <glint/io/model.h>
#include <glint/io/obj.h>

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

int child_main(const std::string& loader, const std::string& path, int reps, unsigned threads) {
  double best = 1e30, check = 0;
  for (int r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    check = load_once(loader, path, threads);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (check < 0) return 1;
    best = std::min(best, seconds);
  }
  std::printf("%.9f %.0f\n", best, check);
  return 0;
}

struct Measurement {
  bool ok = false;
  double seconds = 0, check = 0;
  double peak_mb = 0;
  double cpu_seconds = 0;  // user + system time per load, averaged over the loads
};

Measurement run_child(const std::string& self, const std::string& loader, const std::string& path, int reps,
                      unsigned threads) {
  int pipe_fds[2];
  Measurement m;
  if (pipe(pipe_fds) != 0) return m;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    close(pipe_fds[0]);
    const std::string reps_text = std::to_string(reps), threads_text = std::to_string(threads);
    execl(self.c_str(), self.c_str(), "--child", loader.c_str(), path.c_str(), reps_text.c_str(), threads_text.c_str(),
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
    m.cpu_seconds = (seconds(usage.ru_utime) + seconds(usage.ru_stime)) / reps;
  }
  return m;
}

// A height-field grid written as OBJ: all vertices first, then triangles, as
// Blender writes them; `full` adds vt and vn and writes f v/vt/vn.
void generate(const std::string& path, double target_mb, bool full) {
  const long width = 2000;
  // Bytes per grid row, measured on one formatted row of each kind.
  const double row_bytes = full ? 2000.0 * (30 + 22 + 31 + 2 * 50) : 2000.0 * (30 + 2 * 26);
  const long rows = std::max(2L, static_cast<long>(target_mb * 1e6 / row_bytes));
  const double width_f = static_cast<double>(width), rows_f = static_cast<double>(rows);
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (out == nullptr) {
    std::perror(path.c_str());
    std::exit(1);
  }
  std::vector<char> buffer(1 << 20);
  std::setvbuf(out, buffer.data(), _IOFBF, buffer.size());
  std::fprintf(out, "# glint benchmark grid %ld x %ld%s\n", width, rows, full ? " with vt and vn" : "");
  for (long j = 0; j < rows; ++j) {
    for (long i = 0; i < width; ++i) {
      const double x = static_cast<double>(i) / width_f, y = static_cast<double>(j) / rows_f;
      const double z = 0.05 * std::sin(40 * x) * std::cos(30 * y);
      std::fprintf(out, "v %.6f %.6f %.6f\n", x, y, z);
    }
  }
  if (full) {
    for (long j = 0; j < rows; ++j) {
      for (long i = 0; i < width; ++i) std::fprintf(out, "vt %.6f %.6f\n", double(i) / width_f, double(j) / rows_f);
    }
    for (long j = 0; j < rows; ++j) {
      for (long i = 0; i < width; ++i) {
        const double x = static_cast<double>(i) / width_f, y = static_cast<double>(j) / rows_f;
        const double dx = 2.0 * std::cos(40 * x) * std::cos(30 * y), dy = -1.5 * std::sin(40 * x) * std::sin(30 * y);
        const double length = std::sqrt(dx * dx + dy * dy + 1.0);
        std::fprintf(out, "vn %.6f %.6f %.6f\n", -dx / length, -dy / length, 1.0 / length);
      }
    }
  }
  for (long j = 0; j + 1 < rows; ++j) {
    for (long i = 0; i + 1 < width; ++i) {
      const long a = j * width + i + 1, b = a + 1, c = a + width, d = c + 1;
      if (full) {
        std::fprintf(out, "f %ld/%ld/%ld %ld/%ld/%ld %ld/%ld/%ld\n", a, a, a, b, b, b, d, d, d);
        std::fprintf(out, "f %ld/%ld/%ld %ld/%ld/%ld %ld/%ld/%ld\n", a, a, a, d, d, d, c, c, c);
      } else {
        std::fprintf(out, "f %ld %ld %ld\nf %ld %ld %ld\n", a, b, d, a, d, c);
      }
    }
  }
  std::fclose(out);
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

}  // namespace

int main(int argc, char** argv) {
  if (argc == 6 && std::strcmp(argv[1], "--child") == 0) {
    return child_main(argv[2], argv[3], std::atoi(argv[4]), static_cast<unsigned>(std::atoi(argv[5])));
  }
  std::string models = std::string(GLINT_SOURCE_DIR) + "/../shared/models";
  double size_mb = 250;
  int reps = 3;
  unsigned threads = 2;
  bool keep = false;
  std::string loader_list = "glint,glint-1t,glint+mesh,tinyobjloader,assimp";
  std::string file_filter;  // empty: every file; else a comma-separated list of labels' first words
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--models" && i + 1 < argc)
      models = argv[++i];
    else if (arg == "--size-mb" && i + 1 < argc)
      size_mb = std::atof(argv[++i]);
    else if (arg == "--reps" && i + 1 < argc)
      reps = std::atoi(argv[++i]);
    else if (arg == "--threads" && i + 1 < argc)
      threads = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (arg == "--keep")
      keep = true;
    else if (arg == "--loaders" && i + 1 < argc)
      loader_list = argv[++i];
    else if (arg == "--files" && i + 1 < argc)
      file_filter = argv[++i];
    else {
      std::fprintf(
          stderr,
          "usage: %s [--models DIR] [--size-mb 250] [--reps 3] [--threads 2] [--keep]\n"
          "       [--loaders glint,glint-1t,glint+mesh,tinyobjloader,assimp] [--files positions,v/vt/vn,...]\n",
          argv[0]);
      return 2;
    }
  }
  const std::string self = fs::canonical("/proc/self/exe").string();

  std::vector<std::pair<std::string, std::string>> files;  // label, path
  for (const char* name :
       {"stanford-bunny/stanford-bunny.obj", "spot/spot.obj", "suzanne/suzanne.obj", "cornell_box/cornell_box.obj"}) {
    if (fs::exists(models + "/" + name)) files.emplace_back(fs::path(name).filename().string(), models + "/" + name);
  }
  std::vector<std::string> generated;
  if (size_mb > 0) {
    for (const bool full : {false, true}) {
      const std::string path = std::string("/tmp/glint-bench-") + (full ? "full" : "positions") + ".obj";
      if (!(keep && fs::exists(path))) {
        std::fprintf(stderr, "generating %s (%.0f MB)...\n", path.c_str(), size_mb);
        generate(path, size_mb, full);
      }
      files.emplace_back(full ? "generated v/vt/vn" : "generated positions", path);
      generated.push_back(path);
    }
  }
  const Measurement baseline = run_child(self, "none", "", 1, threads);
  std::printf(
      "loaders: glint (%u threads), glint-1t (1 thread), glint+mesh (read + to_mesh, %u threads),\n"
      "         tinyobjloader (LoadObj, no triangulation), assimp (ReadFile, no post-processing)\n",
      threads, threads);
  std::printf(
      "seconds = best of %d loads (wall clock, warm page cache); CPU s = user + system time per load;\n"
      "peak = the child process's peak RSS (an idle child: %.1f MB)\n\n",
      reps, baseline.peak_mb);
  std::printf("%-22s %8s  %-14s %9s %9s %9s %9s  %s\n", "file", "MB", "loader", "seconds", "MB/s", "CPU s", "peak MB",
              "glint speed-up / memory ratio");
  const std::vector<std::string> loaders = split_list(loader_list);
  const std::vector<std::string> wanted = split_list(file_filter);
  for (const auto& [label, path] : files) {
    if (!wanted.empty() && std::none_of(wanted.begin(), wanted.end(),
                                        [&](const std::string& w) { return label.find(w) != std::string::npos; })) {
      continue;
    }
    const double mb = static_cast<double>(fs::file_size(path)) / 1e6;
    warm_cache(path);
    Measurement glint;
    for (const std::string& loader : loaders) {
      const Measurement m = run_child(self, loader, path, reps, threads);
      if (loader == "glint") glint = m;
      if (!m.ok) {
        std::printf("%-22s %8.2f  %-14s failed\n", label.c_str(), mb, loader.c_str());
        continue;
      }
      std::printf("%-22s %8.2f  %-14s %9.4f %9.1f %9.4f %9.1f", label.c_str(), mb, loader.c_str(), m.seconds,
                  mb / m.seconds, m.cpu_seconds, m.peak_mb);
      if (glint.ok && loader.rfind("glint", 0) != 0) {
        std::printf("  %.1fx faster, %.2fx the memory", m.seconds / glint.seconds, glint.peak_mb / m.peak_mb);
      }
      std::printf("\n");
    }
  }
  if (!keep) {
    for (const std::string& path : generated) fs::remove(path);
  }
  return 0;
}
