/* Cube maps (GL 1.3, ARB_texture_cube_map): six faces of distinct colours
 * and stripes, sampled through GL_REFLECTION_MAP texture generation on a lit
 * sphere (left) and GL_NORMAL_MAP on a teapot (right), with the texture
 * matrix turning the map; the face chosen by the major axis of (s, t, r)
 * and the face coordinates as GL 1.3's table 3.19 gives them. */
#include <GL/glut.h>

#define SIZE 8
static GLubyte faces[6][SIZE][SIZE][4];

static void make_faces(void) {
  static const GLubyte colors[6][3] = {{230, 40, 40}, {40, 230, 40}, {40, 40, 230},
                                       {230, 230, 40}, {40, 230, 230}, {230, 40, 230}};
  int f, i, j;
  for (f = 0; f < 6; f++) {
    for (i = 0; i < SIZE; i++) {
      for (j = 0; j < SIZE; j++) {
        /* A stripe along s on each face, so that the face's orientation shows. */
        const int bright = j < 2 || i == 5;
        faces[f][i][j][0] = (GLubyte)(bright ? 255 : colors[f][0]);
        faces[f][i][j][1] = (GLubyte)(bright ? 255 : colors[f][1]);
        faces[f][i][j][2] = (GLubyte)(bright ? 255 : colors[f][2]);
        faces[f][i][j][3] = 255;
      }
    }
  }
}

static void display(void) {
  const GLfloat light[] = {1.0f, 1.0f, 1.0f, 0.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);

  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  glPushMatrix();
  glTranslatef(-1.2f, 0.0f, 0.0f);
  glutSolidSphere(1.0, 24, 16);
  glPopMatrix();

  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP_ARB);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP_ARB);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP_ARB);
  glMatrixMode(GL_TEXTURE);
  glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glTranslatef(1.2f, 0.0f, 0.0f);
  glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTeapot(0.8);
  glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);

  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  GLuint name;
  int f;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 120);
  glutCreateWindow("Cube map");
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  make_faces();
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_CUBE_MAP, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  for (f = 0; f < 6; f++)
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, faces[f]);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.4, 2.4, -1.2, 1.2, -4.0, 4.0);
  glMatrixMode(GL_MODELVIEW);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
