/* glMaterial between glBegin and glEnd, as course programs use it to give
 * each face of a cube its own colour inside one glBegin(GL_QUADS): Mesa
 * lights every vertex with the material current at its glVertex, so the
 * vertices before a change keep the old material, a strip blends from one
 * material to the next, a flat-shaded triangle takes its provoking (last)
 * vertex's, a back face takes the back material, and after glEnd the last
 * material stays. Drawn once in immediate mode, once from a display list. */
#include <GL/glut.h>

static GLuint cube_list;

static void face_material(const GLfloat* color) { glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color); }

/* A unit cube in one glBegin(GL_QUADS), a material before each face. */
static void cube(void) {
  static const GLfloat colors[6][4] = {{0.9f, 0.1f, 0.1f, 1.0f}, {0.1f, 0.8f, 0.2f, 1.0f}, {0.2f, 0.3f, 0.9f, 1.0f},
                                       {0.9f, 0.8f, 0.1f, 1.0f}, {0.1f, 0.8f, 0.8f, 1.0f}, {0.8f, 0.2f, 0.8f, 1.0f}};
  static const GLfloat normals[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  /* Each face's corners, counter-clockwise seen from outside (times 0.5). */
  static const GLfloat corners[6][4][3] = {
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}}, {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}},
      {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}}, {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}}, {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
  int face, corner;
  glBegin(GL_QUADS);
  for (face = 0; face < 6; ++face) {
    face_material(colors[face]);
    glNormal3fv(normals[face]);
    for (corner = 0; corner < 4; ++corner) {
      const GLfloat* p = corners[face][corner];
      glVertex3f(0.5f * p[0], 0.5f * p[1], 0.5f * p[2]);
    }
  }
  glEnd();
}

static void placed_cube(float x, float y, int from_list) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
  glScalef(0.6f, 0.6f, 0.6f);
  if (from_list)
    glCallList(cube_list);
  else
    cube();
  glPopMatrix();
}

/* A strip whose diffuse changes every second vertex: Gouraud shading
 * blends each material into the next; a specular and shininess change
 * halfway lights the second half's highlights only. */
static void strip(void) {
  static const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1.0f}, white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  int i;
  glBegin(GL_QUAD_STRIP);
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (i = 0; i <= 8; ++i) {
    const GLfloat diffuse[] = {i / 8.0f, 0.3f, 1.0f - i / 8.0f, 1.0f};
    const float x = -1.4f + 0.125f * (float)i;
    if (i % 2 == 0) glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    if (i == 4) {
      glMaterialfv(GL_FRONT, GL_SPECULAR, white);
      glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    }
    glNormal3f(0.3f * (float)(i - 4) / 4.0f, 0.0f, 1.0f);
    glVertex2f(x, -0.85f);
    glVertex2f(x, -0.35f);
  }
  glEnd();
  glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
}

/* Flat shading: each triangle's colour is its last vertex's material,
 * set just before that vertex. */
static void flat_triangles(void) {
  static const GLfloat orange[] = {1.0f, 0.5f, 0.0f, 1.0f}, teal[] = {0.0f, 0.6f, 0.5f, 1.0f};
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-0.2f, -0.85f);
  glVertex2f(0.3f, -0.85f);
  face_material(orange);
  glVertex2f(0.05f, -0.35f);
  glVertex2f(0.35f, -0.85f);
  glVertex2f(0.85f, -0.85f);
  face_material(teal);
  glVertex2f(0.6f, -0.35f);
  glEnd();
  glShadeModel(GL_SMOOTH);
}

/* Two-sided lighting: a quad turned away shows its back material, changed
 * inside the primitive for both sides (Mesa 22's llvmpipe reads a back
 * material given alone between glBegin and glEnd wrongly: docs/opengl.md).
 * Then a quad drawn after glEnd with no glMaterial of its own: the last
 * material. */
static void back_faces(void) {
  static const GLfloat side_a[] = {0.9f, 0.9f, 0.2f, 1.0f}, side_b[] = {0.2f, 0.9f, 0.9f, 1.0f};
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glPushMatrix();
  glTranslatef(1.15f, -0.6f, 0.0f);
  glRotatef(180.0f, 0.0f, 1.0f, 0.0f);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, side_a);
  glVertex2f(-0.2f, -0.25f);
  glVertex2f(0.2f, -0.25f);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, side_b);
  glVertex2f(0.2f, 0.25f);
  glVertex2f(-0.2f, 0.25f);
  glEnd();
  glPopMatrix();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(1.0f, 0.5f);
  glVertex2f(1.4f, 0.5f);
  glVertex2f(1.4f, 0.9f);
  glVertex2f(1.0f, 0.9f);
  glEnd();
}

/* Colour material tracking the diffuse while a glMaterial of the emission
 * (not tracked) changes inside the primitive. */
static void tracked(void) {
  static const GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f}, glow[] = {0.3f, 0.0f, 0.3f, 1.0f};
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glColor3f(0.2f, 0.7f, 0.3f);
  glVertex2f(-0.1f, 0.55f);
  glVertex2f(0.4f, 0.55f);
  glMaterialfv(GL_FRONT, GL_EMISSION, glow);
  glColor3f(0.8f, 0.8f, 0.8f);
  glVertex2f(0.4f, 0.95f);
  glVertex2f(-0.1f, 0.95f);
  glEnd();
  glDisable(GL_COLOR_MATERIAL);
  glMaterialfv(GL_FRONT, GL_EMISSION, none);
}

static void display(void) {
  static const GLfloat grey[] = {0.6f, 0.6f, 0.6f, 1.0f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
  placed_cube(-1.0f, 0.45f, 0);
  placed_cube(-0.3f, 0.45f, 1);
  strip();
  flat_triangles();
  back_faces();
  tracked();
  glFlush();
}

int main(int argc, char** argv) {
  static const GLfloat position[] = {0.5f, 1.0f, 1.0f, 0.0f};
  static const GLfloat grey[] = {0.5f, 0.5f, 0.5f, 1.0f};
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(300, 200);
  glutCreateWindow("material_per_vertex");
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.5, 1.5, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  cube_list = glGenLists(1);
  glNewList(cube_list, GL_COMPILE);
  cube();
  glEndList();
  glutDisplayFunc(display);
  glutMainLoop();
  return 0;
}
