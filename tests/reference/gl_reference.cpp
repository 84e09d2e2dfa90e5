#include "reference/gl_reference.h"

#include "reference/scene_calls.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <glint/core/image_file.h>
#include <glint/scene/registry.h>
#include <glint/scene/render.h>

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <glm/gtc/type_ptr.hpp>

namespace glint::test {
namespace {

struct ContextDeleter {
  void operator()(osmesa_context* c) const { OSMesaDestroyContext(c); }
};

GLenum glu_style(const std::string& s) {
  return s == "line" ? GLU_LINE : s == "point" ? GLU_POINT : s == "silhouette" ? GLU_SILHOUETTE : GLU_FILL;
}

bool is_glu_quadric(const std::string& type) {
  return type == "sphere" || type == "cylinder" || type == "disk" || type == "partialDisk";
}

Status draw_quadric(const scene::SceneObject& object) {
  const scene::ParamValues& p = object.params;
  const std::string& type = object.type;
  GLUquadric* q = gluNewQuadric();
  gluQuadricDrawStyle(q, glu_style(p.string("style")));
  const std::string& normals = p.string("normals");
  gluQuadricNormals(q, normals == "flat" ? GLU_FLAT : normals == "none" ? GLU_NONE : GLU_SMOOTH);
  gluQuadricOrientation(q, p.string("orientation") == "inside" ? GLU_INSIDE : GLU_OUTSIDE);
  gluQuadricTexture(q, p.boolean("texture") ? GL_TRUE : GL_FALSE);
  if (type == "sphere") {
    gluSphere(q, p.number("radius"), int(p.integer("slices")), int(p.integer("stacks")));
  } else if (type == "cylinder") {
    gluCylinder(q, p.number("baseRadius"), p.number("topRadius"), p.number("height"), int(p.integer("slices")),
                int(p.integer("stacks")));
  } else if (type == "disk") {
    gluDisk(q, p.number("innerRadius"), p.number("outerRadius"), int(p.integer("slices")), int(p.integer("loops")));
  } else {
    gluPartialDisk(q, p.number("innerRadius"), p.number("outerRadius"), int(p.integer("slices")),
                   int(p.integer("loops")), p.number("startAngle"), p.number("sweepAngle"));
  }
  gluDeleteQuadric(q);
  return {};
}

// A scene material's texture as an OpenGL program would set it up: mipmaps
// built by GLU, trilinear filtering, repeat wrapping, GL_MODULATE.
Result<GLuint> load_texture(const std::string& path, std::map<std::string, GLuint>& loaded) {
  if (auto it = loaded.find(path); it != loaded.end()) return it->second;
  auto image = read_image_rgba8(path);
  if (!image) return image.error();
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, image->width, image->height, GL_RGBA, GL_UNSIGNED_BYTE,
                    image->samples.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return loaded[path] = name;
}

GLenum gl_primitive(geometry::Primitive type) {
  switch (type) {
    case geometry::Primitive::points: return GL_POINTS;
    case geometry::Primitive::lines: return GL_LINES;
    case geometry::Primitive::line_strip: return GL_LINE_STRIP;
    case geometry::Primitive::line_loop: return GL_LINE_LOOP;
    case geometry::Primitive::triangles: return GL_TRIANGLES;
    case geometry::Primitive::triangle_strip: return GL_TRIANGLE_STRIP;
    case geometry::Primitive::triangle_fan: return GL_TRIANGLE_FAN;
    case geometry::Primitive::quads: return GL_QUADS;
    case geometry::Primitive::quad_strip: return GL_QUAD_STRIP;
    case geometry::Primitive::polygon: return GL_POLYGON;
  }
  return GL_POINTS;
}

void draw_ranges(const geometry::Mesh& mesh, std::optional<std::uint32_t> material) {
  for (const geometry::PrimitiveRange& range : mesh.ranges)
    if (!material || range.material == *material)
      glDrawElements(gl_primitive(range.type), GLsizei(range.count), GL_UNSIGNED_INT,
                     mesh.indices.data() + range.first);
}

// An object type without a GLU call: the mesh glint's own type builds (in
// the same build context as glint's renderer), sent with vertex arrays under
// the renderer's rules (docs/scene-format.md): vertex colours drawn lit are
// GL_COLOR_MATERIAL (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); a model's
// own materials are drawn in index order, those with opacity < 1 blended
// (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) without depth writes, those with
// illum 0 unlit.
Status draw_built_mesh(const scene::SceneDescription& scene, const scene::SceneObject& object,
                       scene::BuildContext& context, std::map<std::string, GLuint>& textures) {
  const scene::ObjectType* type = scene::builtin_types().find(object.type);
  if (type == nullptr) return make_error("no OpenGL reference for object type " + object.type);
  context.labels.clear();
  context.eye = scene::eye_in_object(scene.camera, object.transform);
  auto built = type->build(object.params, context);
  if (!built) return built.error();
  const geometry::Mesh& mesh = *built;
  const bool lit = scene.lighting.enabled && !type->unlit;
  if (lit)
    glEnable(GL_LIGHTING);
  else
    glDisable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  if (!mesh.normals.empty()) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  } else {
    glNormal3f(0, 0, 1);
  }
  if (!mesh.texcoords.empty()) {
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, mesh.texcoords.data());
  }
  if (!mesh.colors.empty()) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, mesh.colors.data());
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
  }
  if (object.has_material || mesh.materials.empty()) {
    draw_ranges(mesh, std::nullopt);
  } else {
    for (std::uint32_t m = 0; m < mesh.materials.size(); ++m) {
      const geometry::MeshMaterial& material = mesh.materials[m];
      const render::Material gl = scene::gl_material(material);
      // With GL_COLOR_MATERIAL on, glMaterial's ambient and diffuse are
      // overridden by the colour array; disabled around the call as a program would.
      glDisable(GL_COLOR_MATERIAL);
      set_material(GL_FRONT_AND_BACK, gl);
      if (!mesh.colors.empty()) glEnable(GL_COLOR_MATERIAL);
      glColor4fv(glm::value_ptr(gl.diffuse));
      if (lit && material.illum != 0)
        glEnable(GL_LIGHTING);
      else
        glDisable(GL_LIGHTING);
      const bool translucent = material.opacity < 1.0f;
      if (translucent) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
      }
      auto map = material.maps.find("map_Kd");
      if (map != material.maps.end() && !mesh.texcoords.empty()) {
        if (auto name = load_texture(map->second.file, textures)) {
          glEnable(GL_TEXTURE_2D);
          glBindTexture(GL_TEXTURE_2D, *name);
        }
      } else {
        glDisable(GL_TEXTURE_2D);
      }
      draw_ranges(mesh, m);
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
    }
  }
  glDisable(GL_COLOR_MATERIAL);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  if (scene.lighting.enabled)
    glEnable(GL_LIGHTING);
  else
    glDisable(GL_LIGHTING);
  return {};
}

Result<Image8> draw_with_mesa(const scene::SceneDescription& scene, bool wireframe) {
  GLINT_TRY(check_fixed_function(scene));

  const int width = scene.image.width, height = scene.image.height;
  std::unique_ptr<osmesa_context, ContextDeleter> context(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
  if (!context) return make_error("OSMesaCreateContextExt failed");
  std::vector<unsigned char> buffer(std::size_t(width) * height * 4);
  if (!OSMesaMakeCurrent(context.get(), buffer.data(), GL_UNSIGNED_BYTE, width, height))
    return make_error("OSMesaMakeCurrent failed");

  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  if (wireframe) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  std::map<std::string, GLuint> textures;
  scene::BuildContext build_context;
  build_context.base_dir = scene.base_dir;
  GLINT_TRY(draw_scene(scene, [&](const scene::SceneObject& object) -> Status {
    if (!object.texture.empty()) {
      auto name = load_texture((std::filesystem::path(scene.base_dir) / object.texture).string(), textures);
      if (!name) return name.error();
      glEnable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, *name);
    } else {
      glDisable(GL_TEXTURE_2D);
    }
    return is_glu_quadric(object.type) ? draw_quadric(object) : draw_built_mesh(scene, object, build_context, textures);
  }));
  return image_from_gl_rows(buffer, width, height);
}

}  // namespace

Result<Image8> render_with_mesa(const scene::SceneDescription& scene) { return draw_with_mesa(scene, false); }

Result<Image8> render_with_mesa_wireframe(const scene::SceneDescription& scene) { return draw_with_mesa(scene, true); }

}  // namespace glint::test
