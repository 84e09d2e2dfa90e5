/* glCopyPixels: a drawn scene copied elsewhere, onto itself shifted (the
 * source is read before anything is written), zoomed and mirrored, with a
 * scale on red, from a source partly outside the window, and through a
 * display list. GL_DEPTH copies move the depth of a quad so that a later
 * rectangle is hidden where the copied depth is nearer. */
#include <GL/glut.h>

static GLuint list;

static void scene(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(4, 4);
  glColor3f(0, 1, 0); glVertex2f(44, 8);
  glColor3f(0, 0, 1); glVertex2f(20, 40);
  glEnd();
  glColor3f(1, 1, 1);
  glBegin(GL_LINES);
  glVertex2f(4, 44); glVertex2f(44, 30);
  glEnd();
}

static void display(void) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  scene();
  glRasterPos2i(60, 4);
  glCopyPixels(0, 0, 48, 48, GL_COLOR);
  glRasterPos2i(70, 14); /* overlapping its own source */
  glCopyPixels(60, 4, 48, 48, GL_COLOR);
  glRasterPos2i(130, 4);
  glPixelZoom(1.5f, 0.75f);
  glCopyPixels(0, 0, 48, 48, GL_COLOR);
  glRasterPos2i(230, 4);
  glPixelZoom(-1.0f, 1.0f);
  glPixelTransferf(GL_RED_SCALE, 0.3f);
  glCopyPixels(0, 0, 48, 48, GL_COLOR);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelZoom(1.0f, 1.0f);
  glRasterPos2i(4, 60);
  glCopyPixels(-10, -10, 40, 40, GL_COLOR); /* source below and left of the window */
  glCallList(list);

  /* Depth: a near quad's depth copied to the right, then a far rectangle. */
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.8f, 0.8f, 0.2f);
  glBegin(GL_QUADS);
  glVertex3f(120, 70, 0.5f); glVertex3f(150, 70, 0.5f); glVertex3f(150, 100, 0.5f); glVertex3f(120, 100, 0.5f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glColor3f(0.5f, 0.2f, 0.7f);
  glRasterPos2i(170, 70);
  glEnable(GL_DEPTH_TEST);
  glCopyPixels(120, 70, 30, 30, GL_DEPTH);
  glColor3f(0.2f, 0.9f, 0.9f);
  glRectf(160, 80, 220, 90); /* at depth 0.5: behind the copied depth (0.25) */
  glDisable(GL_DEPTH_TEST);
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 110);
  glutCreateWindow("copy_pixels");
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glRasterPos2i(60, 60);
  glPixelZoom(2.0f, -1.0f);
  glCopyPixels(0, 0, 24, 24, GL_COLOR);
  glPixelZoom(1.0f, 1.0f);
  glEndList();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
