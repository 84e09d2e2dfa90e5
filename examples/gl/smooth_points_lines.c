/* Antialiased points and lines (GL_POINT_SMOOTH, GL_LINE_SMOOTH) as programs
 * draw them: blended over a background with GL_SRC_ALPHA,
 * GL_ONE_MINUS_SRC_ALPHA, at several sizes and widths, at whole, half and
 * odd fractional positions, translucent, smooth-shaded, very short, stippled;
 * unblended, where every fragment of a point's or line's footprint is
 * written; and a wire cube in perspective with the depth test. */
#include <GL/glut.h>
#include <math.h>

static void points_row(float y, float alpha) {
  static const float sizes[] = {1.0f, 2.0f, 3.0f, 4.0f, 5.5f, 8.0f, 12.0f};
  int i;
  for (i = 0; i < 7; ++i) {
    glPointSize(sizes[i]);
    glColor4f(1.0f, 0.8f - 0.1f * (float)i, 0.2f + 0.1f * (float)i, alpha);
    glBegin(GL_POINTS);
    glVertex2f(12.0f + 26.0f * (float)i, y);
    glVertex2f(12.5f + 26.0f * (float)i, y + 14.5f);
    glVertex2f(12.3f + 26.0f * (float)i, y + 29.7f);
    glEnd();
  }
}

static void lines_fan(float cx, float cy, float width, float alpha) {
  int i;
  glLineWidth(width);
  glBegin(GL_LINES);
  for (i = 0; i < 9; ++i) {
    float angle = 0.2f + 0.37f * (float)i;
    glColor4f(1.0f, 1.0f - 0.1f * (float)i, 0.3f, alpha);
    glVertex2f(cx + 3.0f * cosf(angle), cy + 3.0f * sinf(angle));
    glColor4f(0.2f, 0.5f, 1.0f, alpha);
    glVertex2f(cx + 17.0f * cosf(angle), cy + 17.0f * sinf(angle));
  }
  glEnd();
}

static void display(void) {
  int i;
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 200.0, 0.0, 250.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* A checked strip to blend over. */
  glColor3f(0.25f, 0.35f, 0.25f);
  for (i = 0; i < 10; ++i) glRectf(20.0f * (float)i, 0.0f, 20.0f * (float)i + 10.0f, 250.0f);

  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_POINT_SMOOTH);
  points_row(150.0f, 1.0f);
  points_row(110.0f, 0.6f);
  glDisable(GL_POINT_SMOOTH);

  glEnable(GL_LINE_SMOOTH);
  glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
  lines_fan(20.0f, 80.0f, 1.0f, 1.0f);
  lines_fan(58.0f, 80.0f, 1.5f, 1.0f);
  lines_fan(96.0f, 80.0f, 2.0f, 0.7f);
  lines_fan(134.0f, 80.0f, 3.0f, 1.0f);
  lines_fan(172.0f, 80.0f, 5.0f, 0.8f);
  /* Along rows and columns, at whole and half coordinates, and very short. */
  glLineWidth(1.0f);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glBegin(GL_LINES);
  glVertex2f(5.0f, 52.0f);
  glVertex2f(60.0f, 52.0f);
  glVertex2f(5.0f, 56.5f);
  glVertex2f(60.0f, 56.5f);
  glVertex2f(64.5f, 40.0f);
  glVertex2f(64.5f, 60.0f);
  glVertex2f(70.2f, 50.3f);
  glVertex2f(70.6f, 50.5f);
  glVertex2f(74.0f, 50.0f);
  glVertex2f(75.5f, 51.0f);
  glEnd();
  glLineWidth(2.5f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(82.0f, 40.0f);
  glVertex2f(110.0f, 44.0f);
  glVertex2f(100.0f, 62.0f);
  glEnd();
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x33ff);
  glLineWidth(1.5f);
  glBegin(GL_LINES);
  glVertex2f(5.0f, 44.0f);
  glVertex2f(75.0f, 36.0f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);

  /* Unblended: each fragment of the footprint writes its colour. */
  glDisable(GL_BLEND);
  glColor4f(0.9f, 0.4f, 0.1f, 1.0f);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  glVertex2f(120.0f, 40.0f);
  glVertex2f(150.0f, 60.0f);
  glEnd();
  glEnable(GL_POINT_SMOOTH);
  glPointSize(6.0f);
  glBegin(GL_POINTS);
  glVertex2f(160.3f, 50.6f);
  glEnd();
  glDisable(GL_POINT_SMOOTH);

  /* A wire cube in perspective, depth-tested, blended. */
  glEnable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glViewport(50, 190, 100, 60);
  gluPerspective(45.0, 100.0 / 60.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.5f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glLineWidth(1.5f);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glutWireCube(1.5);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LINE_SMOOTH);
  glViewport(0, 0, 200, 250);
  glFlush();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 250);
  glutCreateWindow("smooth_points_lines");
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
