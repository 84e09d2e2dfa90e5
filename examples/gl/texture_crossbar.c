/* The texture environment crossbar (GL 1.4, ARB_texture_env_crossbar):
 * GL_TEXTUREn as a GL_COMBINE source reads unit n's texel at the fragment,
 * with unit n's own coordinates. Unit 0's combine reading unit 1's texel,
 * and the reverse; both reading each other; alpha from another unit, over
 * blending; a third unit interpolating the first two's texels; a
 * referenced unit that is disabled, and one whose texture is incomplete
 * (Mesa reads such a unit's texel as (0, 0, 0, 0): the spec leaves it
 * undefined); lines and points through the crossbar. */
#include <GL/glut.h>

#define SIZE 16
static GLubyte checker[SIZE][SIZE][4];
static GLubyte gradient[SIZE][SIZE][4];
static GLubyte rings[SIZE][SIZE][4];
static GLuint names[4];

static void make_textures(void) {
  int i, j;
  for (i = 0; i < SIZE; i++)
    for (j = 0; j < SIZE; j++) {
      const int on = ((i / 4) ^ (j / 4)) & 1;
      const int d = (i - 8) * (i - 8) + (j - 8) * (j - 8);
      checker[i][j][0] = (GLubyte)(on ? 230 : 40);
      checker[i][j][1] = (GLubyte)(on ? 190 : 70);
      checker[i][j][2] = (GLubyte)(on ? 50 : 210);
      checker[i][j][3] = (GLubyte)(on ? 255 : 90);
      gradient[i][j][0] = (GLubyte)(j * 16);
      gradient[i][j][1] = (GLubyte)(255 - i * 12);
      gradient[i][j][2] = (GLubyte)(100 + i * 9);
      gradient[i][j][3] = (GLubyte)(j * 17);
      rings[i][j][0] = (GLubyte)((d / 8) % 2 ? 250 : 20);
      rings[i][j][1] = 120;
      rings[i][j][2] = (GLubyte)((d / 8) % 2 ? 30 : 240);
      rings[i][j][3] = (GLubyte)(d * 2 > 255 ? 255 : d * 2);
    }
  glGenTextures(4, names);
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
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, rings);
  /* Incomplete: a mipmapping filter and level 0 only. */
  glBindTexture(GL_TEXTURE_2D, names[3]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, rings);
}

/* A unit's texture, enabled or not, and its combiner: RGB = function(a0, a1,
 * a2 with SRC_ALPHA), alpha = REPLACE(alpha_source). */
static void unit(GLenum u, GLuint name, int enabled, GLenum function, GLenum a0, GLenum a1, GLenum a2,
                 GLenum alpha_source) {
  glActiveTexture(u);
  glBindTexture(GL_TEXTURE_2D, name);
  if (enabled)
    glEnable(GL_TEXTURE_2D);
  else
    glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, function);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, a0);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, a1);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, a2);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, alpha_source);
}

static void off(GLenum u) {
  glActiveTexture(u);
  glDisable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

/* Unit 0's coordinates run over the quad twice, unit 1's once turned, unit
 * 2's once, moved a little so that no texel edge passes through a pixel centre. */
static void corner(float s, float t, float x, float y) {
  glMultiTexCoord2f(GL_TEXTURE0, 2 * s, 2 * t);
  glMultiTexCoord2f(GL_TEXTURE1, t, 1 - s);
  glMultiTexCoord2f(GL_TEXTURE2, s + 0.01f, t + 0.013f);
  glVertex2f(x, y);
}

static void quad(float x, float y) {
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.5f, 0.3f, 0.8f);
  corner(0, 0, x, y);
  corner(1, 0, x + 40, y);
  glColor4f(0.3f, 0.8f, 0.9f, 0.6f);
  corner(1, 1, x + 40, y + 40);
  corner(0, 1, x, y + 40);
  glEnd();
}

static void display(void) {
  glClearColor(0.15f, 0.15f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, 320.0, 0.0, 96.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();

  /* Unit 0 modulates its texel by unit 1's; unit 1 passes it on. */
  unit(GL_TEXTURE0, names[0], 1, GL_MODULATE, GL_TEXTURE, GL_TEXTURE1, GL_PRIMARY_COLOR, GL_TEXTURE1);
  unit(GL_TEXTURE1, names[1], 1, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS);
  quad(4, 52);
  /* The reverse: unit 1 subtracts unit 0's texel (not unit 0's result) from its own. */
  unit(GL_TEXTURE0, names[0], 1, GL_MODULATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_PRIMARY_COLOR, GL_PRIMARY_COLOR);
  unit(GL_TEXTURE1, names[1], 1, GL_SUBTRACT, GL_TEXTURE, GL_TEXTURE0, GL_PREVIOUS, GL_TEXTURE0);
  quad(48, 52);
  /* Each reads the other: unit 0 interpolates unit 1's texel and the colour
   * by its own alpha, unit 1 adds unit 0's texel, signed, to that. */
  unit(GL_TEXTURE0, names[0], 1, GL_INTERPOLATE, GL_TEXTURE1, GL_PRIMARY_COLOR, GL_TEXTURE, GL_TEXTURE);
  unit(GL_TEXTURE1, names[1], 1, GL_ADD_SIGNED, GL_PREVIOUS, GL_TEXTURE0, GL_PREVIOUS, GL_TEXTURE1);
  quad(92, 52);
  /* Alpha from the other unit, blended. */
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  unit(GL_TEXTURE0, names[0], 1, GL_REPLACE, GL_TEXTURE, GL_TEXTURE, GL_TEXTURE, GL_TEXTURE1);
  unit(GL_TEXTURE1, names[1], 1, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS);
  quad(136, 52);
  glDisable(GL_BLEND);
  /* A third unit interpolating unit 0's and unit 1's texels by its own alpha. */
  unit(GL_TEXTURE0, names[0], 1, GL_REPLACE, GL_PRIMARY_COLOR, GL_PRIMARY_COLOR, GL_PRIMARY_COLOR, GL_PRIMARY_COLOR);
  unit(GL_TEXTURE1, names[1], 1, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS);
  unit(GL_TEXTURE2, names[2], 1, GL_INTERPOLATE, GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE, GL_PREVIOUS);
  quad(180, 52);
  off(GL_TEXTURE2);

  /* Unit 1 disabled: unit 0's ADD of it leaves the texel, and an
   * interpolation by its alpha takes the second argument. */
  unit(GL_TEXTURE0, names[0], 1, GL_ADD, GL_TEXTURE, GL_TEXTURE1, GL_PRIMARY_COLOR, GL_PRIMARY_COLOR);
  unit(GL_TEXTURE1, names[1], 0, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS);
  quad(4, 6);
  unit(GL_TEXTURE0, names[0], 1, GL_INTERPOLATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_TEXTURE1, GL_TEXTURE);
  quad(48, 6);
  /* Unit 0 disabled, read by unit 1. */
  unit(GL_TEXTURE0, names[0], 0, GL_REPLACE, GL_TEXTURE, GL_TEXTURE, GL_TEXTURE, GL_TEXTURE);
  unit(GL_TEXTURE1, names[1], 1, GL_INTERPOLATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_TEXTURE0, GL_TEXTURE);
  quad(92, 6);
  /* Unit 1 enabled with an incomplete texture. */
  unit(GL_TEXTURE0, names[0], 1, GL_INTERPOLATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_TEXTURE1, GL_TEXTURE1);
  unit(GL_TEXTURE1, names[3], 1, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS);
  quad(136, 6);

  /* Lines and points: unit 0 modulating unit 1's texel. */
  unit(GL_TEXTURE0, names[0], 1, GL_MODULATE, GL_TEXTURE, GL_TEXTURE1, GL_PRIMARY_COLOR, GL_TEXTURE1);
  unit(GL_TEXTURE1, names[1], 1, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS, GL_PREVIOUS);
  glLineWidth(3);
  glBegin(GL_LINES);
  glColor3f(1, 1, 1);
  corner(0, 0, 230, 10);
  corner(1, 1, 310, 90);
  corner(0, 1, 230, 90);
  corner(1, 0, 310, 10);
  glEnd();
  glPointSize(5);
  glBegin(GL_POINTS);
  corner(0.3f, 0.2f, 240.5f, 50.5f);
  corner(0.6f, 0.9f, 300.5f, 50.5f);
  corner(0.9f, 0.4f, 270.5f, 20.5f);
  glEnd();
  off(GL_TEXTURE1);
  off(GL_TEXTURE0);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
  glutInitWindowSize(320, 96);
  glutCreateWindow("texture_crossbar");
  make_textures();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
