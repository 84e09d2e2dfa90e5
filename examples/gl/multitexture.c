/* Multitexture (GL 1.3, ARB_multitexture): two texture units combined in
 * order. Unit 0 holds a checkerboard turned by its own texture matrix,
 * unit 1 a soft gradient modulated over it; glMultiTexCoord gives each
 * unit its own coordinates per vertex, immediate and from a display list,
 * and client arrays of both units (glClientActiveTexture) draw the third
 * shape. The last quad combines through GL_COMBINE with GL_PREVIOUS (unit
 * 0's result) and GL_PRIMARY_COLOR, and a luminance texture on unit 1
 * with GL_ADD. */
#include <GL/glut.h>

#define SIZE 16
static GLubyte checker[SIZE][SIZE][4];
static GLubyte gradient[SIZE][SIZE][4];
static GLubyte spots[SIZE][SIZE];
static GLuint names[3];
static GLuint list;

static const GLfloat positions[] = {0.1f, -0.9f, 0.9f, -0.9f, 0.9f, -0.1f, 0.1f, -0.1f};
static const GLfloat coords0[] = {0.0f, 0.0f, 2.0f, 0.0f, 2.0f, 2.0f, 0.0f, 2.0f};
static const GLfloat coords1[] = {1.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1.0f, 0.0f, 0.0f};

static void make_textures(void) {
  int i, j;
  for (i = 0; i < SIZE; i++) {
    for (j = 0; j < SIZE; j++) {
      const int on = ((i / 4) ^ (j / 4)) & 1;
      checker[i][j][0] = (GLubyte)(on ? 240 : 30);
      checker[i][j][1] = (GLubyte)(on ? 200 : 60);
      checker[i][j][2] = (GLubyte)(on ? 40 : 200);
      checker[i][j][3] = 255;
      gradient[i][j][0] = (GLubyte)(j * 16);
      gradient[i][j][1] = (GLubyte)(255 - i * 16);
      gradient[i][j][2] = (GLubyte)(128 + i * 8);
      gradient[i][j][3] = (GLubyte)(255 - j * 8);
      spots[i][j] = (GLubyte)(((i - 8) * (i - 8) + (j - 8) * (j - 8)) < 20 ? 180 : 0);
    }
  }
  glGenTextures(3, names);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, checker);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, gradient);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, SIZE, SIZE, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, spots);
}

static void corner(float s0, float t0, float s1, float t1, float x, float y) {
  glMultiTexCoord2f(GL_TEXTURE0, s0, t0);
  glMultiTexCoord2fARB(GL_TEXTURE1_ARB, s1, t1);
  glVertex2f(x, y);
}

static void units(GLenum env1) {
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glTranslatef(-0.5f, -0.5f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env1);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  units(GL_MODULATE);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 1.0f);
  corner(0.0f, 0.0f, 0.0f, 0.0f, -0.9f, 0.1f);
  glColor3f(1.0f, 0.6f, 0.6f);
  corner(1.0f, 0.0f, 1.0f, 0.0f, -0.1f, 0.1f);
  glColor3f(0.6f, 0.6f, 1.0f);
  corner(0.5f, 1.0f, 0.5f, 1.0f, -0.5f, 0.9f);
  glEnd();
  glCallList(list);

  glClientActiveTexture(GL_TEXTURE0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, coords0);
  glClientActiveTextureARB(GL_TEXTURE1_ARB);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, 0, coords1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColor3f(0.9f, 0.9f, 0.9f);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);

  /* Unit 1 combines unit 0's result with the primary colour by its texture's alpha. */
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.9f, 0.3f);
  corner(0.0f, 0.0f, 0.0f, 0.0f, -0.9f, -0.9f);
  corner(1.0f, 0.0f, 1.0f, 0.0f, -0.1f, -0.9f);
  glColor3f(0.9f, 0.2f, 0.8f);
  corner(1.0f, 1.0f, 1.0f, 1.0f, -0.1f, -0.1f);
  corner(0.0f, 1.0f, 0.0f, 1.0f, -0.9f, -0.1f);
  glEnd();

  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE0);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 200);
  glutCreateWindow("Multitexture");
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  make_textures();
  /* A display list keeps each unit's coordinates; unit 1 adds a luminance texture. */
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glBegin(GL_QUADS);
  glColor3f(0.8f, 0.8f, 0.8f);
  corner(0.0f, 0.0f, 0.0f, 0.0f, 0.1f, 0.1f);
  corner(1.0f, 0.0f, 1.0f, 0.0f, 0.9f, 0.1f);
  corner(1.0f, 1.0f, 1.0f, 1.0f, 0.9f, 0.9f);
  corner(0.0f, 1.0f, 0.0f, 1.0f, 0.1f, 0.9f);
  glEnd();
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEndList();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
