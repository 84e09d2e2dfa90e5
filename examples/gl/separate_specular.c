/* GL_SEPARATE_SPECULAR_COLOR (OpenGL 1.2's light model colour control): a
 * textured lit sphere whose highlight is a secondary colour added after
 * texturing, so it stays white over the dark squares. Top row: smooth
 * shaded with GL_SINGLE_COLOR (the highlight modulated by the texture), then
 * separate; bottom row: flat shaded (each facet's provoking vertex's
 * secondary colour), and smooth, two-sided, cut by a clip plane (the inside's
 * back colours, the secondary colours interpolated along the cut) in linear
 * fog (added before fog); then lit wire lines and points, and glRasterPos
 * (whose colour leaves the specular term out). */
#include <GL/glut.h>

#define SIZE 16
static GLubyte checker[SIZE][SIZE][3];

static void make_texture(void) {
  int i, j;
  GLuint name;
  for (i = 0; i < SIZE; i++) {
    for (j = 0; j < SIZE; j++) {
      const int dark = ((i & 2) == 0) ^ ((j & 2) == 0);
      checker[i][j][0] = (GLubyte)(dark ? 40 : 230);
      checker[i][j][1] = (GLubyte)(dark ? 60 : 160 + 5 * j);
      checker[i][j][2] = (GLubyte)(dark ? 120 : 90);
    }
  }
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void sphere(GLUquadric* quadric, float x, float y) {
  glPushMatrix();
  glTranslatef(x, y, -6.0f);
  glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
  gluSphere(quadric, 1.0, 18, 12);
  glPopMatrix();
}

static void display(void) {
  GLfloat position[] = {1.0f, 1.5f, 2.0f, 0.0f};
  GLfloat diffuse[] = {0.9f, 0.85f, 0.8f, 1.0f};
  GLfloat back_diffuse[] = {0.3f, 0.8f, 0.4f, 1.0f};
  GLfloat specular[] = {1.0f, 0.95f, 0.8f, 1.0f};
  GLfloat fog_color[] = {0.2f, 0.25f, 0.4f, 1.0f};
  GLdouble cut[4] = {0.2, 0.3, -1.0, 0.35};
  GLfloat raster[4];
  GLUquadric* quadric = gluNewQuadric();
  gluQuadricTexture(quadric, GL_TRUE);
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back_diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_TEXTURE_2D);

  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  sphere(quadric, -1.25f, 1.2f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  sphere(quadric, 1.25f, 1.2f);

  glShadeModel(GL_FLAT);
  sphere(quadric, -1.25f, -1.2f);
  glShadeModel(GL_SMOOTH);

  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 4.0f);
  glFogf(GL_FOG_END, 9.0f);
  glFogfv(GL_FOG_COLOR, fog_color);
  glEnable(GL_FOG);
  glPushMatrix();
  glTranslatef(1.25f, -1.2f, -6.0f);
  glClipPlane(GL_CLIP_PLANE0, cut);
  glEnable(GL_CLIP_PLANE0);
  glPopMatrix();
  sphere(quadric, 1.25f, -1.2f);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_FOG);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

  /* Lit lines and points, untextured: the secondary colour still added. */
  glDisable(GL_TEXTURE_2D);
  glPushMatrix();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
  glutWireTorus(0.12, 0.4, 8, 16);
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  glNormal3f(0.3f, 0.4f, 0.87f);
  glVertex3f(0.0f, 0.0f, 0.5f);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.2f, -0.6f, 0.5f);
  glEnd();
  glPopMatrix();

  /* The raster colour leaves the specular term out, as Mesa's shade_rastpos does. */
  glNormal3f(0.25f, 0.4f, 0.88f);
  glRasterPos3f(-0.3f, 0.0f, -6.0f);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, raster);
  glDisable(GL_LIGHTING);
  glColor4fv(raster);
  glBegin(GL_QUADS);
  glVertex3f(-0.45f, -0.15f, -5.0f);
  glVertex3f(-0.15f, -0.15f, -5.0f);
  glVertex3f(-0.15f, 0.15f, -5.0f);
  glVertex3f(-0.45f, 0.15f, -5.0f);
  glEnd();
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  gluDeleteQuadric(quadric);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 280);
  glutCreateWindow("Separate specular colour");
  glEnable(GL_DEPTH_TEST);
  make_texture();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
