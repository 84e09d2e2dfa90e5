// consumer OUT_DIR: renders a scene through glint::glint into OUT_DIR/scene.png
// (80x60), then draws a lit teapot with glint::gl through headless GLUT, whose
// one frame goes to OUT_DIR/frame-0000.png (64x48).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <GL/glut.h>

#include <glint/core/png.h>
#include <glint/glut/headless.h>
#include <glint/scene/loader.h>
#include <glint/scene/render.h>

namespace {

constexpr const char* scene_text = R"({
  "image": {"width": 80, "height": 60},
  "lights": [{"position": [2, 3, 4, 0]}],
  "objects": [{"type": "sphere", "radius": 1.5, "slices": 16, "stacks": 8}]
})";

int render_scene_file(const std::string& path) {
  auto scene = glint::scene::parse_scene(scene_text, "consumer", ".");
  if (!scene) {
    std::fprintf(stderr, "consumer: %s\n", scene.error().message().c_str());
    return 1;
  }
  auto image = glint::scene::render_scene(*scene);
  if (!image) {
    std::fprintf(stderr, "consumer: %s\n", image.error().message().c_str());
    return 1;
  }
  if (auto written = glint::write_png(path, *image); !written) {
    std::fprintf(stderr, "consumer: %s\n", written.error().message().c_str());
    return 1;
  }
  return 0;
}

void display() {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  gluLookAt(0.0, 1.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glutSolidTeapot(1.0);
  glutSwapBuffers();
}

void reshape(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, static_cast<double>(width) / height, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  if (int status = render_scene_file(out + "/scene.png"); status != 0) return status;

  setenv(glint::glut::output_variable, out.c_str(), 1);
  int glut_argc = 1;
  glutInit(&glut_argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(64, 48);
  glutCreateWindow("consumer");
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();  // ends the program once the frame is written
  return 1;
}
