/* One point per pixel under gluOrtho2D(0, w, 0, h), as course programs draw
 * a Mandelbrot set: every integer coordinate must land on its own pixel (no
 * row or column lost or drawn twice), with glRecti rectangles and triangles
 * whose edges pass through pixel centres beside it (the fill rule). */
#include <GL/glut.h>

#define WIDTH 160
#define HEIGHT 120

static void display(void) {
  int x, y, i;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  for (y = 0; y < HEIGHT; ++y) {
    for (x = 0; x < WIDTH; ++x) {
      /* Escape time of c = (x0, y0) over a small window of the set. */
      double x0 = -2.2 + 3.0 * x / WIDTH, y0 = -1.2 + 2.4 * y / HEIGHT, zx = 0.0, zy = 0.0;
      for (i = 0; i < 24 && zx * zx + zy * zy < 4.0; ++i) {
        double t = zx * zx - zy * zy + x0;
        zy = 2.0 * zx * zy + y0;
        zx = t;
      }
      /* Distinct colours per column and row parity show a doubled or lost line. */
      glColor3ub((GLubyte)(i * 10), (GLubyte)(x % 2 ? 200 : 90), (GLubyte)(y % 2 ? 220 : 60));
      glVertex2i(x, y);
    }
  }
  glEnd();
  /* Rectangles at integer corners, and one through pixel centres. */
  glColor3f(1.0f, 1.0f, 1.0f);
  glRecti(10, 10, 30, 25);
  glColor3f(1.0f, 0.4f, 0.0f);
  glRectf(40.5f, 10.5f, 60.5f, 25.5f);
  /* Triangles with horizontal and vertical edges through pixel centres, both windings. */
  glColor3f(0.2f, 0.6f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(70.5f, 10.5f);
  glVertex2f(90.5f, 10.5f);
  glVertex2f(70.5f, 30.5f);
  glVertex2f(100.5f, 30.5f);
  glVertex2f(120.5f, 30.5f);
  glVertex2f(120.5f, 10.5f);
  glEnd();
  /* Lines along integer rows and columns, and points of width 2 and 3. */
  glColor3f(1.0f, 1.0f, 0.0f);
  glBegin(GL_LINES);
  glVertex2i(130, 10);
  glVertex2i(130, 40);
  glVertex2i(135, 20);
  glVertex2i(155, 20);
  glEnd();
  glPointSize(2.0f);
  glBegin(GL_POINTS);
  glVertex2i(140, 50);
  glVertex2f(145.5f, 50.5f);
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  glVertex2i(150, 50);
  glVertex2f(155.5f, 50.5f);
  glEnd();
  glPointSize(1.0f);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(WIDTH, HEIGHT);
  glutCreateWindow("One point per pixel");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
