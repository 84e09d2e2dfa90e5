/* Multisampling (GLUT_MULTISAMPLE) of lines and points: lines of widths 1,
 * 1.5, 2 and 3 in a fan of directions, drawn with GL_MULTISAMPLE on (top,
 * rectangles of the line's width at the samples) and off (bottom, aliased),
 * smooth-shaded, stippled, as strips and loops; points of sizes 1 to 6 at
 * whole and fractional positions, with GL_MULTISAMPLE on and off. */
#include <GL/glut.h>
#include <math.h>

#ifndef GL_MULTISAMPLE
#define GL_MULTISAMPLE 0x809D
#endif

static void fan(float cx, float cy, float width) {
  int i;
  glLineWidth(width);
  glBegin(GL_LINES);
  for (i = 0; i < 11; ++i) {
    float angle = 0.13f + 0.571f * (float)i;
    glColor3f(1.0f, 1.0f - 0.08f * (float)i, 0.3f);
    glVertex2f(cx + 4.0f * cosf(angle), cy + 4.0f * sinf(angle));
    glColor3f(0.2f, 0.6f, 1.0f);
    glVertex2f(cx + 22.0f * cosf(angle), cy + 22.0f * sinf(angle));
  }
  glEnd();
}

static void row(float y) {
  static const float widths[] = {1.0f, 1.5f, 2.0f, 3.0f};
  static const float sizes[] = {1.0f, 2.0f, 3.0f, 4.5f, 6.0f};
  int i;
  for (i = 0; i < 4; ++i) fan(30.0f + 52.0f * (float)i, y + 40.0f, widths[i]);
  glColor3f(1.0f, 1.0f, 1.0f);
  glLineWidth(1.0f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(215.0f, y + 10.0f);
  glVertex2f(240.0f, y + 70.0f);
  glVertex2f(262.5f, y + 12.5f);
  glVertex2f(290.0f, y + 40.0f);
  glEnd();
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x0f0f);
  glLineWidth(2.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(300.0f, y + 10.0f);
  glVertex2f(390.0f, y + 20.0f);
  glVertex2f(350.0f, y + 75.0f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  for (i = 0; i < 5; ++i) {
    glPointSize(sizes[i]);
    glColor3f(1.0f, 0.5f + 0.1f * (float)i, 0.2f);
    glBegin(GL_POINTS);
    glVertex2f(10.0f + 12.0f * (float)i, y + 80.0f);
    glVertex2f(70.5f + 12.0f * (float)i, y + 80.5f);
    glVertex2f(130.3f + 12.0f * (float)i, y + 79.8f);
    glEnd();
  }
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 400.0, 0.0, 200.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_MULTISAMPLE);
  row(100.0f);
  glDisable(GL_MULTISAMPLE);
  row(0.0f);
  glEnable(GL_MULTISAMPLE);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_MULTISAMPLE);
  glutInitWindowSize(400, 200);
  glutCreateWindow("multisample_lines");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
