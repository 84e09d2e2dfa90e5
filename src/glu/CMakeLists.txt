# GLU on glint's OpenGL: viewing matrices, projection helpers, mipmaps,
# quadrics and NURBS, through GL's entry points and glint_gl's C++ side
# (<glint/gl/context.h>) as Mesa's GLU goes through libGL.
glint_module(glu DEPS glint_gl glint::geometry glint::render)
