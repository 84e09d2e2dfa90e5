/* Multisampling (GLUT_MULTISAMPLE): where in a pixel an edge starts to
 * cover it. Sixteen rectangles whose left edges lie k/16 of a pixel past a
 * pixel's left side (bottom row), and sixteen whose bottom edges lie k/16
 * above a pixel's bottom (top row), white on black, so that the edge
 * pixels are a few per cent of the picture: Mesa 22.3's llvmpipe covers an
 * edge pixel wholly or not at all, switching where the edge passes its
 * sample 0 at (0.375, 0.875) of the pixel (y up). */
#include <GL/glut.h>
static void display(void) {
  int k;
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 256.0, 0.0, 64.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 1, 1);
  for (k = 0; k < 16; ++k) {
    glRectf(16.0f * k + 4.0f + (float)k / 16.0f, 2.0f, 16.0f * k + 12.0f, 30.0f);
    glRectf(16.0f * k + 1.0f, 34.0f + (float)k / 16.0f, 16.0f * k + 15.0f, 62.0f);
  }
  glutSwapBuffers();
}
int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_MULTISAMPLE);
  glutInitWindowSize(256, 64);
  glutCreateWindow("multisample_edges");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
