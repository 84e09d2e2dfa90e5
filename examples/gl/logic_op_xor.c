/* glLogicOp with GL_COLOR_LOGIC_OP: over a background of stripes, sixteen
 * squares each drawn with one of the sixteen operations (GL_CLEAR ..
 * GL_SET) in one colour; then a rubber-band rectangle as drawing programs
 * make it, with GL_XOR: drawn, drawn again at the same place (which erases
 * it) and drawn once more at its new corner. A last row blends with
 * GL_SRC_ALPHA_SATURATE into a destination whose alpha varies. */
#include <GL/glut.h>

static void band(float x0, float y0, float x1, float y1) {
  glBegin(GL_LINE_LOOP);
  glVertex2f(x0, y0);
  glVertex2f(x1, y0);
  glVertex2f(x1, y1);
  glVertex2f(x0, y1);
  glEnd();
}

static void display(void) {
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  /* The stripes, with alpha running along them for the saturate row. */
  glBegin(GL_QUADS);
  for (i = 0; i < 16; ++i) {
    const float y = 20.0f * (float)i;
    glColor4f(i % 2 ? 0.8f : 0.2f, (float)i / 16.0f, i % 3 ? 0.3f : 0.9f, 0.0f);
    glVertex2f(0.0f, y);
    glColor4f(i % 2 ? 0.8f : 0.2f, (float)i / 16.0f, i % 3 ? 0.3f : 0.9f, 1.0f);
    glVertex2f(320.0f, y);
    glVertex2f(320.0f, y + 20.0f);
    glColor4f(i % 2 ? 0.8f : 0.2f, (float)i / 16.0f, i % 3 ? 0.3f : 0.9f, 0.0f);
    glVertex2f(0.0f, y + 20.0f);
  }
  glEnd();

  glEnable(GL_COLOR_LOGIC_OP);
  glColor3f(0.75f, 0.5f, 0.25f);
  for (i = 0; i < 16; ++i) {
    const float x = 10.0f + 75.0f * (float)(i % 4), y = 110.0f + 50.0f * (float)(i / 4);
    glLogicOp((GLenum)(GL_CLEAR + i));
    glRectf(x, y, x + 60.0f, y + 40.0f);
  }
  glLogicOp(GL_XOR);
  glColor3f(1.0f, 1.0f, 1.0f);
  band(20.0f, 20.0f, 150.0f, 90.0f);
  band(20.0f, 20.0f, 150.0f, 90.0f);
  band(20.0f, 20.0f, 200.0f, 70.0f);
  glDisable(GL_COLOR_LOGIC_OP);

  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  for (i = 0; i < 8; ++i) {
    glColor4f(0.9f, 0.4f, 0.1f, 0.125f * (float)(i + 1));
    glRectf(220.0f, 10.0f + 12.0f * (float)i, 310.0f, 20.0f + 12.0f * (float)i);
  }
  glDisable(GL_BLEND);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (double)w, 0.0, (double)h);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
  glutInitWindowSize(320, 320);
  glutCreateWindow("Logic op");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
