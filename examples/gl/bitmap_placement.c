/* Where glBitmap's pixels land: Mesa floors the raster position after
 * adding 1e-4, so positions at exact integers, at x.5, just below an
 * integer (by 1e-5 and by 1e-3) and negative fractions all land as Mesa
 * draws them; the origin (xorig, yorig) and fractional moves accumulate
 * along a row of bitmaps; GL_UNPACK_ALIGNMENT 1 and 4 rows; a bitmap partly
 * outside the window; scissored, alpha-tested and blended bitmaps; and GLUT
 * text at integer and half-integer raster positions.
 *
 * Mesa's llvmpipe gathers consecutive bitmaps and draws them with the state
 * in force when it draws the gathering (at a colour or depth change, a draw
 * or a flush), so the state a bitmap was called with holds there only if
 * something is drawn before the state changes: draw_nothing() does that. */
#include <GL/freeglut.h>

static const GLubyte arrow[24] = {0x18, 0x00, 0x18, 0x00, 0x18, 0x00, 0x18, 0x00, 0xFF, 0xC0, 0x7F, 0x80,
                                  0x3F, 0x00, 0x1E, 0x00, 0x0C, 0x00, 0x0C, 0x00, 0x00, 0x00, 0xC0, 0xC0};
static GLubyte aligned[12 * 4];

static void at(float x, float y) {
  glRasterPos2f(x, y);
  glBitmap(10, 12, 0, 0, 0, 0, arrow);
}

/* A point outside the view: a draw, which makes Mesa draw the bitmaps it gathered. */
static void draw_nothing(void) {
  glBegin(GL_POINTS);
  glVertex2f(-10, -10);
  glEnd();
}

static void display(void) {
  int i;
  glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1, 1, 1);
  at(4, 4);
  at(18.5f, 4.5f);
  at(32.99999f, 4.99999f);
  at(46.999f, 4.999f);
  at(60.3f, 4.7f);
  at(-3.5f, 20);    /* starts left of the window */
  glRasterPos2f(80.25f, 4.25f);
  for (i = 0; i < 6; i++) glBitmap(10, 12, 2.5f, 1.25f, 11.3f, 0.4f, arrow);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glColor3f(0.2f, 1.0f, 0.4f);
  glRasterPos2i(4, 24);
  glBitmap(10, 12, 0, 0, 0, 0, aligned);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

  glEnable(GL_SCISSOR_TEST);
  glScissor(24, 24, 8, 8);
  glColor3f(1, 0.3f, 0.3f);
  at(22, 22);
  draw_nothing();
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glColor4f(1, 1, 0, 0.4f);
  at(40, 24); /* fails the alpha test */
  glColor4f(1, 1, 0, 0.6f);
  at(54, 24);
  draw_nothing();
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1, 0.5f, 1, 0.5f);
  at(68, 24);
  draw_nothing();
  glDisable(GL_BLEND);

  glColor3f(0.9f, 0.9f, 0.9f);
  glRasterPos2i(4, 44);
  glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char*)"bitmaps at integers");
  glRasterPos2f(4.5f, 60.5f);
  glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char*)"at half pixels");
  glFlush();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0, w, 0, h);
  glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char** argv) {
  int i;
  for (i = 0; i < 12; i++) {
    aligned[i * 4] = arrow[i * 2];
    aligned[i * 4 + 1] = arrow[i * 2 + 1];
    aligned[i * 4 + 2] = aligned[i * 4 + 3] = 0xFF; /* padding the bitmap must not read */
  }
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
  glutInitWindowSize(160, 76);
  glutCreateWindow("bitmap_placement");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
