/* Depth textures and shadow comparison (ARB_depth_texture, ARB_shadow):
 * the depth buffer of a scene drawn from the light is copied into a
 * GL_DEPTH_COMPONENT texture (glCopyTexImage2D), then the scene is drawn
 * from the eye with eye-linear texture generation of s, t, r and q through
 * the light's projection, each fragment's r compared with the stored depth
 * (GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, linear filtering after the
 * comparison) and the result modulating the lit colour as luminance. */
#include <GL/glut.h>

#define MAP 128
static const GLfloat light_position[] = {2.0f, 3.0f, 2.5f, 1.0f};

static void scene(void) {
  glColor3f(0.9f, 0.9f, 0.9f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glVertex3f(-2.0f, 0.0f, 2.0f);
  glVertex3f(2.0f, 0.0f, 2.0f);
  glVertex3f(2.0f, 0.0f, -2.0f);
  glVertex3f(-2.0f, 0.0f, -2.0f);
  glEnd();
  glColor3f(0.9f, 0.3f, 0.2f);
  glPushMatrix();
  glTranslatef(0.0f, 0.7f, 0.0f);
  glutSolidCube(0.8);
  glTranslatef(-1.0f, 0.0f, 0.6f);
  glColor3f(0.2f, 0.4f, 0.9f);
  glutSolidSphere(0.4, 16, 12);
  glPopMatrix();
}

static void light_view(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, 1.0, 2.0, 8.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(light_position[0], light_position[1], light_position[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void display(void) {
  GLdouble planes[4][4];
  GLfloat m[16];
  int i;
  /* The light's depths. */
  glViewport(0, 0, MAP, MAP);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  light_view();
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  scene();
  glDisable(GL_POLYGON_OFFSET_FILL);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, MAP, MAP, 0);

  /* The texture matrix's rows, bias * light projection * light view, as eye planes. */
  glPushMatrix();
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.5f);
  glScalef(0.5f, 0.5f, 0.5f);
  gluPerspective(60.0, 1.0, 2.0, 8.0);
  gluLookAt(light_position[0], light_position[1], light_position[2], 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  glPopMatrix();
  for (i = 0; i < 4; i++) {
    planes[i][0] = m[i];
    planes[i][1] = m[4 + i];
    planes[i][2] = m[8 + i];
    planes[i][3] = m[12 + i];
  }

  glViewport(0, 0, 200, 200);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.5, 4.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  /* Eye planes given under the view only: they then map world coordinates. */
  glTexGendv(GL_S, GL_EYE_PLANE, planes[0]);
  glTexGendv(GL_T, GL_EYE_PLANE, planes[1]);
  glTexGendv(GL_R, GL_EYE_PLANE, planes[2]);
  glTexGendv(GL_Q, GL_EYE_PLANE, planes[3]);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_TEXTURE_GEN_Q);
  glEnable(GL_TEXTURE_2D);
  scene();
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_TEXTURE_GEN_Q);
  glutSwapBuffers();
}

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 200);
  glutCreateWindow("Shadow comparison");
  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
