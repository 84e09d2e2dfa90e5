/* Driven by the mouse: a left click picks the square under the pointer
 * (selection with gluPickMatrix) and colours it; a right-button drag slides
 * the row of squares; the wheel (freeglut's buttons 3 and 4, or
 * glutMouseWheelFunc) zooms; passive motion highlights the square under
 * the pointer; a reshape keeps the squares' size in pixels. Every event
 * redraws, so a scripted run writes one frame per event (tests/gl runs it
 * against glint and against Mesa + freeglut with the same script). */
#include <GL/glut.h>

#define SQUARES 4

static int width = 240, height = 160;
static int picked = -1, hovered = -1, pressed = 0;
static float slide = 0.0f, zoom = 1.0f;
static int drag_x = 0, dragging = 0;

static void squares(void) {
  int i;
  for (i = 0; i < SQUARES; ++i) {
    const float x = -0.75f + 0.5f * (float)i + slide;
    glLoadName((GLuint)i);
    if (i == picked)
      glColor3f(1.0f, 0.2f, 0.2f);
    else if (i == hovered)
      glColor3f(0.2f, 0.8f, 0.2f);
    else
      glColor3f(0.3f, 0.3f, 0.9f);
    glRectf(x - 0.18f * zoom, -0.3f * zoom, x + 0.18f * zoom, 0.3f * zoom);
  }
}

static void projection(void) { gluOrtho2D(-1.0, 1.0, -1.0, 1.0); }

/* The square under window point (x, y), or -1. */
static int pick(int x, int y) {
  GLuint buffer[64];
  GLint viewport[4], hits, i, best = -1;
  GLuint nearest = 0xffffffffu;
  glGetIntegerv(GL_VIEWPORT, viewport);
  glSelectBuffer(64, buffer);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(0);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 3.0, 3.0, viewport);
  projection();
  glMatrixMode(GL_MODELVIEW);
  squares();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  hits = glRenderMode(GL_RENDER);
  for (i = 0; i < hits; ++i) { /* one name per record: count, zmin, zmax, name */
    if (buffer[i * 4 + 1] <= nearest) {
      nearest = buffer[i * 4 + 1];
      best = (GLint)buffer[i * 4 + 3];
    }
  }
  return best;
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  squares();
  /* a bar while the left button is down */
  if (pressed) {
    glColor3f(1.0f, 1.0f, 0.0f);
    glRectf(-0.9f, -0.9f, 0.9f, -0.8f);
  }
  glutSwapBuffers();
}

static void mouse(int button, int state, int x, int y) {
  if (button == GLUT_LEFT_BUTTON) {
    pressed = state == GLUT_DOWN;
    if (state == GLUT_DOWN) picked = pick(x, y);
  } else if (button == GLUT_RIGHT_BUTTON) {
    dragging = state == GLUT_DOWN;
    drag_x = x;
  } else if (button == 3 && state == GLUT_DOWN) {
    zoom *= 1.25f;
  } else if (button == 4 && state == GLUT_DOWN) {
    zoom /= 1.25f;
  }
  glutPostRedisplay();
}

static void motion(int x, int y) {
  (void)y;
  if (dragging) {
    slide += 2.0f * (float)(x - drag_x) / (float)width;
    drag_x = x;
  }
  glutPostRedisplay();
}

static void passive(int x, int y) {
  hovered = pick(x, y);
  glutPostRedisplay();
}

static void reshape(int w, int h) {
  width = w;
  height = h;
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  projection();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(width, height);
  glutCreateWindow("mouse pick");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutPassiveMotionFunc(passive);
  glutMainLoop();
  return 0;
}
