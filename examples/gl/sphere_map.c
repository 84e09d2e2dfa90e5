/* Environment mapping with GL_SPHERE_MAP texture generation: a procedural
 * "sky and ground" sphere-map image reflected by a sphere, a torus and a
 * teapot under a perspective camera, with lighting modulating the
 * reflection. The reflected coordinates are s and t only (the spec's rule). */
#include <GL/glut.h>

#define SIZE 64
static GLubyte environment[SIZE][SIZE][3];

static void make_environment(void) {
  int i, j;
  for (i = 0; i < SIZE; i++) {
    for (j = 0; j < SIZE; j++) {
      const int band = ((i / 4) + (j / 8)) & 1;
      environment[i][j][0] = (GLubyte)(i < SIZE / 2 ? 60 + band * 40 : 120 + 2 * i);
      environment[i][j][1] = (GLubyte)(i < SIZE / 2 ? 120 + band * 60 : 160 + i);
      environment[i][j][2] = (GLubyte)(i < SIZE / 2 ? 40 : 255 - band * 50);
    }
  }
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glPushMatrix();
  glTranslatef(-2.2f, 0.0f, 0.0f);
  glutSolidSphere(1.0, 32, 24);
  glPopMatrix();
  glPushMatrix();
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.35, 0.75, 24, 32);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(2.2f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glutSolidTeapot(0.8);
  glPopMatrix();
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, (double)w / (double)h, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -7.0f);
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(256, 128);
  glutCreateWindow("Sphere map");
  glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  make_environment();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, environment);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutMainLoop();
  return 0;
}
