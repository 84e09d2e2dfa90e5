// Issue 10's benchmark: one OpenGL 1.x program, built from this source
// against glint_gl (gl_bench_glint), against Mesa's OSMesa (gl_bench_mesa,
// llvmpipe) and, for issue 23, against TinyGL (gl_bench_tinygl, when
// GLINT_TINYGL_DIR names a built TinyGL tree; bench/gl/tinygl.sh). Only the
// context set-up and scene 4's per-pixel lighting differ: glint takes
// glShadeModel(GL_PHONG_WIN), Mesa an equivalent GLSL 1.20 program.
//   gl_bench_glint|gl_bench_mesa|gl_bench_tinygl SCENE FRAMES THREADS [PNG]
// SCENE: sphere-immediate, sphere-list (the same strips compiled once into a
// display list), sphere-arrays, fill, phong-teapot, model, terrain,
// drawpixels (a 1024 x 1024 RGBA image drawn with glDrawPixels each frame,
// as course programs draw a Mandelbrot set). TinyGL draws the two
// immediate-mode sphere scenes only: it has no glDrawElements.
// Draws 3 warm-up frames, then times FRAMES frames (each cleared, drawn and
// finished with glFinish) and prints one line of key=value pairs. THREADS
// sets glint's rasterizer threads (glint::gl::set_threads) or LP_NUM_THREADS
// (read when the first OSMesa context is made). PNG writes the last frame.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#if defined(GLINT_BENCH_MESA)
#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#elif defined(GLINT_BENCH_TINYGL)
#include <GL/gl.h>
extern "C" {  // TinyGL's zbuffer.h declares C functions without saying so
#include <zbuffer.h>
}
#else
#include <GL/gl.h>
#include <glint/gl/context.h>
#endif

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <glint/core/png.h>
#include <glint/geometry/normals.h>
#include <glint/geometry/teapot.h>
#include <glint/io/model.h>
#include <glint/terrain/terrain.h>
#include <glint/terrain/terrain_mesh.h>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "gl_bench: %s\n", message.c_str());
  std::exit(1);
}

#ifdef GLINT_BENCH_TINYGL
// TinyGL has only the scalar forms of these.
void glNormal3fv(const GLfloat* v) { glNormal3f(v[0], v[1], v[2]); }
void glVertex3fv(const GLfloat* v) { glVertex3f(v[0], v[1], v[2]); }
#endif

// Indexed triangles with per-vertex normals and (optionally) colours, as client arrays.
struct Model {
  std::vector<float> positions, normals, colors;  // 3, 3 and 4 floats per vertex
  std::vector<GLuint> indices;                    // GL_TRIANGLES
  [[nodiscard]] std::size_t triangles() const { return indices.size() / 3; }
};

Model from_mesh(const glint::geometry::Mesh& mesh) {
  Model m;
  for (const auto& range : mesh.ranges) {
    if (range.type != glint::geometry::Primitive::triangles) fail("expected a mesh of GL_TRIANGLES");
    m.indices.insert(m.indices.end(), mesh.indices.begin() + range.first,
                     mesh.indices.begin() + range.first + range.count);
  }
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) m.positions.push_back(mesh.positions[i][k]);
    const glm::vec3 n = mesh.normals.empty() ? glm::vec3(0, 0, 1) : mesh.normals[i];
    for (int k = 0; k < 3; ++k) m.normals.push_back(n[k]);
    if (!mesh.colors.empty())
      for (int k = 0; k < 4; ++k) m.colors.push_back(mesh.colors[i][k]);
  }
  return m;
}

// A unit sphere of slices x stacks quads (2 triangles each): 256 x 256 = 131,072 triangles.
constexpr int sphere_slices = 256, sphere_stacks = 256;

Model sphere() {
  Model m;
  for (int j = 0; j <= sphere_stacks; ++j) {
    const double phi = M_PI * j / sphere_stacks;
    for (int i = 0; i <= sphere_slices; ++i) {
      const double theta = 2 * M_PI * i / sphere_slices;
      const float n[3] = {float(std::sin(phi) * std::cos(theta)), float(std::sin(phi) * std::sin(theta)),
                          float(std::cos(phi))};
      m.positions.insert(m.positions.end(), n, n + 3);
      m.normals.insert(m.normals.end(), n, n + 3);
    }
  }
  for (int j = 0; j < sphere_stacks; ++j) {
    for (int i = 0; i < sphere_slices; ++i) {
      const GLuint a = GLuint(j * (sphere_slices + 1) + i), b = a + 1, c = a + sphere_slices + 1, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  }
  return m;
}

// 200 large overlapping triangles in [-1.3, 1.3]^2 at random depths, normals leaning up to 0.4 from +z.
Model fill_triangles() {
  Model m;
  std::uint32_t seed = 7;
  auto random = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(seed >> 8) / float(1u << 24);
  };
  for (int t = 0; t < 200; ++t) {
    const float z = -1.0f + 1.9f * random();
    for (int k = 0; k < 3; ++k) {
      m.positions.insert(m.positions.end(), {random() * 2.6f - 1.3f, random() * 2.6f - 1.3f, z});
      const glm::vec3 n = glm::normalize(glm::vec3(random() * 0.8f - 0.4f, random() * 0.8f - 0.4f, 1.0f));
      m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
      m.indices.push_back(GLuint(m.indices.size()));
    }
  }
  return m;
}

// Splits every triangle into four at its edge midpoints (shared between
// neighbours), normals averaged and renormalised: the shape is unchanged.
Model subdivide(const Model& in) {
  Model out = in;
  out.indices.clear();
  std::unordered_map<std::uint64_t, GLuint> midpoints;
  midpoints.reserve(in.indices.size());
  auto midpoint = [&](GLuint a, GLuint b) {
    const std::uint64_t key = a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
    auto [it, fresh] = midpoints.try_emplace(key, GLuint(out.positions.size() / 3));
    if (!fresh) return it->second;
    glm::vec3 n;
    for (int k = 0; k < 3; ++k) {
      out.positions.push_back((in.positions[a * 3 + k] + in.positions[b * 3 + k]) * 0.5f);
      n[k] = in.normals[a * 3 + k] + in.normals[b * 3 + k];
    }
    const float length = glm::length(n);
    if (length > 0) n /= length;
    out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
    return it->second;
  };
  for (std::size_t t = 0; t + 2 < in.indices.size(); t += 3) {
    const GLuint a = in.indices[t], b = in.indices[t + 1], c = in.indices[t + 2];
    const GLuint ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.indices.insert(out.indices.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  return out;
}

// The Stanford bunny (69,451 triangles), smooth normals, subdivided twice: 1,111,216 triangles.
Model bunny() {
  const char* path = "/work/shared/models/stanford-bunny/stanford-bunny.obj";
  auto loaded = glint::io::load_model(path);
  if (!loaded) fail(std::string(path) + ": " + loaded.error().what);
  Model m = from_mesh(glint::geometry::smooth_normals(loaded->mesh));
  // Centre it and scale its height to 2.
  glm::vec3 low(1e30f), high(-1e30f);
  for (std::size_t i = 0; i < m.positions.size(); i += 3) {
    const glm::vec3 p(m.positions[i], m.positions[i + 1], m.positions[i + 2]);
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const glm::vec3 centre = (low + high) * 0.5f;
  const float scale = 2.0f / (high.y - low.y);
  for (std::size_t i = 0; i < m.positions.size(); ++i) m.positions[i] = (m.positions[i] - centre[int(i % 3)]) * scale;
  return subdivide(subdivide(m));
}

// A 1025 x 1025 fBm terrain (2,097,152 triangles), vertex colours by elevation.
Model terrain(double& generate_seconds) {
  const auto start = Clock::now();
  glint::terrain::TerrainOptions options;
  options.size = 1025;
  options.dimension = 2.2;
  auto field = glint::terrain::generate_terrain(options);
  if (!field) fail("terrain: " + field.error().what);
  const glint::terrain::TerrainModel model = glint::terrain::terrain_model(*field, {});
  generate_seconds = seconds_since(start);
  return from_mesh(model.mesh);
}

void light(GLenum id, glm::vec4 position, glm::vec4 diffuse, glm::vec4 specular) {
  glEnable(id);
  glLightfv(id, GL_POSITION, glm::value_ptr(position));
  glLightfv(id, GL_DIFFUSE, glm::value_ptr(diffuse));
  glLightfv(id, GL_SPECULAR, glm::value_ptr(specular));
}

void material(glm::vec4 diffuse, glm::vec4 specular, float shininess) {
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, glm::value_ptr(diffuse));
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(specular));
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

void draw_arrays(const Model& m) {
#ifdef GLINT_BENCH_TINYGL
  (void)m;
  fail("TinyGL has no glDrawElements: only the sphere-immediate and sphere-list scenes");
#else
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, m.positions.data());
  glNormalPointer(GL_FLOAT, 0, m.normals.data());
  if (!m.colors.empty()) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, m.colors.data());
  }
  glDrawElements(GL_TRIANGLES, GLsizei(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
#endif
}

// The sphere in immediate mode, one triangle strip per stack, as course programs send it.
void draw_immediate_sphere(const Model& m) {
  const int row = sphere_slices + 1;
  for (int j = 0; j < sphere_stacks; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= sphere_slices; ++i) {
      for (int k = 0; k < 2; ++k) {
        const std::size_t v = std::size_t((j + k) * row + i) * 3;
        glNormal3fv(&m.normals[v]);
        glVertex3fv(&m.positions[v]);
      }
    }
    glEnd();
  }
}

#ifdef GLINT_BENCH_MESA
// GL's lighting equation for directional lights with an infinite viewer
// (what the fixed-function pipeline does per vertex), per fragment.
const char* phong_vertex_shader = R"(#version 120
varying vec3 normal;
void main() {
  normal = gl_NormalMatrix * gl_Normal;
  gl_Position = ftransform();
}
)";

const char* phong_fragment_shader = R"(#version 120
varying vec3 normal;
void main() {
  vec3 n = normalize(normal);
  vec4 color = gl_FrontLightModelProduct.sceneColor;
  for (int i = 0; i < 3; ++i) {
    vec3 l = normalize(gl_LightSource[i].position.xyz);
    vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));
    float n_dot_l = dot(n, l);
    color += gl_FrontLightProduct[i].ambient;
    if (n_dot_l > 0.0) {
      color += n_dot_l * gl_FrontLightProduct[i].diffuse;
      float n_dot_h = dot(n, h);
      if (n_dot_h > 0.0) color += pow(n_dot_h, gl_FrontMaterial.shininess) * gl_FrontLightProduct[i].specular;
    }
  }
  gl_FragColor = vec4(clamp(color.rgb, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    fail(std::string("shader: ") + log);
  }
  return shader;
}

GLuint phong_program() {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile(GL_VERTEX_SHADER, phong_vertex_shader));
  glAttachShader(program, compile(GL_FRAGMENT_SHADER, phong_fragment_shader));
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) fail("the Phong program does not link");
  return program;
}
#endif

struct Scene {
  int width = 1920, height = 1080;
  Model model;
  bool immediate = false;
  bool display_list = false;  // immediate-mode strips compiled into list 1 once
  bool phong = false;
  bool color_material = false;
  glm::mat4 projection{1.0f}, view{1.0f};
  int lights = 1;
  glm::vec4 diffuse{0.8f, 0.6f, 0.3f, 1}, specular{0.5f, 0.5f, 0.5f, 1};
  float shininess = 30;
  double setup_seconds = 0;
  std::vector<GLubyte> image;  // drawpixels: the RGBA image each frame draws
};

// An escape-time picture of the Mandelbrot set, RGBA bytes, rows bottom-up.
std::vector<GLubyte> mandelbrot_image(int width, int height) {
  std::vector<GLubyte> image(std::size_t(width) * std::size_t(height) * 4);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const double cx = -2.2 + 3.0 * i / width, cy = -1.5 + 3.0 * j / height;
      double x = 0, y = 0;
      int n = 0;
      for (; n < 64 && x * x + y * y < 4; ++n) {
        const double t = x * x - y * y + cx;
        y = 2 * x * y + cy;
        x = t;
      }
      GLubyte* p = &image[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 4];
      p[0] = GLubyte(n * 4 % 256);
      p[1] = GLubyte(n * 9 % 256);
      p[2] = GLubyte(n == 64 ? 0 : 255 - n * 3);
      p[3] = 255;
    }
  }
  return image;
}

Scene make_scene(const std::string& name) {
  Scene s;
  const auto start = Clock::now();
  const float aspect = 1920.0f / 1080.0f;
  if (name == "sphere-immediate" || name == "sphere-list") {
    s.width = s.height = 1024;
    s.model = sphere();
    s.immediate = true;
    s.projection = glm::perspective(glm::radians(40.0f), 1.0f, 1.0f, 10.0f);
    s.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.2f));
    s.display_list = name == "sphere-list";
  } else if (name == "sphere-arrays") {
    s.model = sphere();
    s.projection = glm::perspective(glm::radians(60.0f), aspect, 0.5f, 10.0f);
    s.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.0f));
  } else if (name == "fill") {
    s.model = fill_triangles();
    s.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, -2.0f, 2.0f);
  } else if (name == "phong-teapot") {
    s.model = from_mesh(glint::geometry::glut_teapot(1.0, glint::geometry::GlutStyle::solid));
    s.phong = true;
    s.lights = 3;
    s.shininess = 60;
    s.specular = {0.7f, 0.7f, 0.7f, 1};
    s.projection = glm::perspective(glm::radians(40.0f), aspect, 0.5f, 10.0f);
    s.view = glm::lookAt(glm::vec3(0.6f, 1.2f, 2.7f), glm::vec3(0.05f, 0, 0), glm::vec3(0, 1, 0));
  } else if (name == "model") {
    s.model = bunny();
    s.diffuse = {0.75f, 0.72f, 0.65f, 1};
    s.projection = glm::perspective(glm::radians(40.0f), aspect, 0.5f, 10.0f);
    s.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3.0f));
  } else if (name == "terrain") {
    double generate = 0;
    s.model = terrain(generate);
    s.color_material = true;
    s.specular = glm::vec4(0, 0, 0, 1);
    s.projection = glm::perspective(glm::radians(45.0f), aspect, 0.05f, 10.0f);
    s.view = glm::lookAt(glm::vec3(0, -1.05f, 0.75f), glm::vec3(0, 0, 0), glm::vec3(0, 0, 1));
  } else if (name == "drawpixels") {
    s.width = s.height = 1024;
    s.image = mandelbrot_image(s.width, s.height);
  } else {
    fail("unknown scene '" + name +
         "' (sphere-immediate, sphere-list, sphere-arrays, fill, phong-teapot, model, terrain, drawpixels)");
  }
  s.setup_seconds = seconds_since(start);
  return s;
}

void setup_state(const Scene& s) {
  glViewport(0, 0, s.width, s.height);
  glClearColor(0.1f, 0.1f, 0.15f, 1);
  if (!s.image.empty()) {  // a picture copied in: no depth test, no lighting, identity matrices
#ifdef GLINT_BENCH_TINYGL
    fail("TinyGL has no glPixelStorei: only the sphere-immediate and sphere-list scenes");
#else
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    return;
#endif
  }
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(s.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();  // lights in eye space
  light(GL_LIGHT0, {0.4f, 0.6f, 1.0f, 0}, {1, 1, 1, 1}, {1, 1, 1, 1});
  if (s.lights == 3) {
    light(GL_LIGHT1, {-1.0f, 0.3f, 0.4f, 0}, {0.3f, 0.35f, 0.6f, 1}, {0.4f, 0.4f, 0.6f, 1});
    light(GL_LIGHT2, {0.2f, -1.0f, 0.6f, 0}, {0.5f, 0.3f, 0.2f, 1}, {0.5f, 0.4f, 0.3f, 1});
  }
  material(s.diffuse, s.specular, s.shininess);
  if (s.color_material) {
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
  }
  glLoadMatrixf(glm::value_ptr(s.view));
  if (s.display_list) {
    glNewList(1, GL_COMPILE);
    draw_immediate_sphere(s.model);
    glEndList();
  }
  if (s.phong) {
#if defined(GLINT_BENCH_TINYGL)
    fail("TinyGL has no per-pixel lighting");
#elif defined(GLINT_BENCH_MESA)
    glUseProgram(phong_program());
#else
    glShadeModel(GL_PHONG_WIN);
#endif
  }
}

void draw_frame(const Scene& s) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!s.image.empty()) {
    glRasterPos2f(-1, -1);  // the lower-left corner of the window
    // const_cast: TinyGL's glDrawPixels takes a non-const pointer.
    glDrawPixels(s.width, s.height, GL_RGBA, GL_UNSIGNED_BYTE, const_cast<GLubyte*>(s.image.data()));
  } else if (s.display_list)
    glCallList(1);
  else if (s.immediate)
    draw_immediate_sphere(s.model);
  else
    draw_arrays(s.model);
  glFinish();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: %s SCENE FRAMES THREADS [PNG]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  const int frames = std::atoi(argv[2]);
  const int threads = std::atoi(argv[3]);
  if (frames < 1 || threads < 1) {
    std::fprintf(stderr, "gl_bench: FRAMES and THREADS must be at least 1\n");
    return 2;
  }
  const Scene scene = make_scene(name);

#ifdef GLINT_BENCH_MESA
  const char* implementation = "mesa";
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  setenv("GALLIUM_DRIVER", "llvmpipe", 1);
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (context == nullptr) fail("OSMesaCreateContextExt failed");
  std::vector<GLubyte> buffer(std::size_t(scene.width) * std::size_t(scene.height) * 4);
  if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, scene.width, scene.height))
    fail("OSMesaMakeCurrent failed");
#elif defined(GLINT_BENCH_TINYGL)
  const char* implementation = "tinygl";
  if (threads != 1) fail("TinyGL rasterises on one thread: THREADS must be 1");
  ZBuffer* zbuffer = ZB_open(scene.width, scene.height, ZB_MODE_RGBA, 0);
  if (zbuffer == nullptr) fail("ZB_open failed");
  glInit(zbuffer);
  glSetEnableSpecular(GL_TRUE);  // off by default in TinyGL; the other two light specularly
#else
  const char* implementation = "glint";
  if (auto made = glint::gl::create_context(scene.width, scene.height); !made) fail(made.error().what);
  glint::gl::set_threads(unsigned(threads));
#endif

  setup_state(scene);
  const auto first = Clock::now();
  draw_frame(scene);
  const double first_frame = seconds_since(first);
  for (int i = 0; i < 2; ++i) draw_frame(scene);
  const auto start = Clock::now();
  for (int i = 0; i < frames; ++i) draw_frame(scene);
  const double elapsed = seconds_since(start);

  if (argc == 5) {
    glint::Image8 image(scene.width, scene.height, 3);
#ifdef GLINT_BENCH_TINYGL
    std::vector<PIXEL> pixels(std::size_t(scene.width) * std::size_t(scene.height));
    ZB_copyFrameBuffer(zbuffer, pixels.data(), scene.width * GLint(sizeof(PIXEL)));
    for (int y = 0; y < scene.height; ++y)  // rows top-down, 0x00RRGGBB
      for (int x = 0; x < scene.width; ++x) {
        const PIXEL p = pixels[std::size_t(y) * std::size_t(scene.width) + std::size_t(x)];
        GLubyte* out = image.pixel(x, y);
        out[0] = GLubyte(p >> 16), out[1] = GLubyte(p >> 8), out[2] = GLubyte(p);
      }
#else
    std::vector<GLubyte> rgba(std::size_t(scene.width) * std::size_t(scene.height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    for (int y = 0; y < scene.height; ++y)
      for (int x = 0; x < scene.width; ++x)
        std::memcpy(image.pixel(x, scene.height - 1 - y), &rgba[(std::size_t(y) * scene.width + x) * 4], 3);
#endif
    if (auto written = glint::write_png(argv[4], image); !written) fail(written.error().what);
  }

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double fps = frames / elapsed;
  std::printf(
      "scene=%s impl=%s threads=%d size=%dx%d triangles=%zu frames=%d setup_s=%.3f first_frame_s=%.4f "
      "fps=%.3f triangles_per_s=%.4g pixels_per_s=%.4g peak_rss_mib=%.1f\n",
      name.c_str(), implementation, threads, scene.width, scene.height, scene.model.triangles(), frames,
      scene.setup_seconds, first_frame, fps, fps * double(scene.model.triangles()),
      fps * double(scene.width) * double(scene.height), double(usage.ru_maxrss) / 1024.0);
  return 0;
}
