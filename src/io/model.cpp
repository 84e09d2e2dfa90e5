// <glint/io/model.h>: load_model, which reads OBJ through glint's own reader
// and every other format through the Open Asset Import Library. Assimp's
// polygons are triangulated by glint's own triangulator (so `glint info`
// can count faces by degree), and node transforms are applied.

#include <filesystem>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <glint/core/input_file.h>
#include <glint/core/text.h>
#include <glint/io/model.h>
#include <glint/io/triangulate.h>

namespace glint::io {
namespace {

// Assimp opens the files a model names (glTF buffers, textures it embeds)
// through this: only regular files, and with a folder given only those in it.
class CheckedIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit CheckedIOSystem(std::string confine_to) : confine_to_(std::move(confine_to)) {}
  bool Exists(const char* file) const override { return allowed(file) && DefaultIOSystem::Exists(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return allowed(file) ? DefaultIOSystem::Open(file, mode) : nullptr;
  }

 private:
  [[nodiscard]] bool allowed(const char* file) const {
    return (confine_to_.empty() || is_inside_folder(file, confine_to_)) && check_regular_file(file).ok();
  }
  std::string confine_to_;
};

// Names from the file quoted in a message: escaped, and cut past 1000
// characters (a texture's path is no use without its end).
std::string quote(std::string_view text) { return "'" + quoted_excerpt(text, 1000) + "'"; }

glm::mat4 to_glm(const aiMatrix4x4& m) {
  // Assimp's matrices are row-major; GLM's are column-major.
  return glm::mat4(m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4);
}

glm::vec3 color(const aiMaterial& material, const char* key, unsigned type, unsigned index, glm::vec3 fallback) {
  aiColor3D value;
  if (material.Get(key, type, index, value) == AI_SUCCESS) return {value.r, value.g, value.b};
  return fallback;
}

geometry::MeshMaterial convert_material(const aiMaterial& source, const std::filesystem::path& folder) {
  geometry::MeshMaterial m;
  aiString name;
  if (source.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) m.name = name.C_Str();
  m.ambient = color(source, AI_MATKEY_COLOR_AMBIENT, m.ambient);
  m.diffuse = color(source, AI_MATKEY_COLOR_DIFFUSE, m.diffuse);
  m.specular = color(source, AI_MATKEY_COLOR_SPECULAR, m.specular);
  m.emission = color(source, AI_MATKEY_COLOR_EMISSIVE, m.emission);
  float value = 0.0f;
  if (source.Get(AI_MATKEY_SHININESS, value) == AI_SUCCESS) m.shininess = value;
  if (source.Get(AI_MATKEY_OPACITY, value) == AI_SUCCESS) m.opacity = value;
  const std::pair<aiTextureType, const char*> maps[] = {
      {aiTextureType_DIFFUSE, "map_Kd"},  {aiTextureType_SPECULAR, "map_Ks"},  {aiTextureType_AMBIENT, "map_Ka"},
      {aiTextureType_EMISSIVE, "map_Ke"}, {aiTextureType_SHININESS, "map_Ns"}, {aiTextureType_OPACITY, "map_d"},
      {aiTextureType_HEIGHT, "map_bump"}, {aiTextureType_NORMALS, "norm"},     {aiTextureType_DISPLACEMENT, "disp"}};
  for (const auto& [type, key] : maps) {
    aiString path;
    if (source.GetTextureCount(type) == 0 || source.GetTexture(type, 0, &path) != AI_SUCCESS) continue;
    std::string file = path.C_Str();
    // "*0" names a texture embedded in the file; others are paths beside the model.
    if (!file.empty() && file[0] != '*' && std::filesystem::path(file).is_relative()) {
      file = (folder / file).string();
    }
    m.maps[key] = {file, ""};
  }
  return m;
}

class SceneConverter {
 public:
  SceneConverter(const aiScene& scene, LoadedModel& out) : scene_(scene), out_(out) {}

  void node(const aiNode& node, const glm::mat4& parent) {
    const glm::mat4 transform = parent * to_glm(node.mTransformation);
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[i]];
      const auto first_range = static_cast<std::uint32_t>(out_.mesh.ranges.size());
      add_mesh(mesh, transform, normal_matrix);
      const auto count = static_cast<std::uint32_t>(out_.mesh.ranges.size()) - first_range;
      if (count == 0) continue;
      out_.mesh.objects.push_back({node.mName.C_Str(), first_range, count});
      out_.mesh.groups.push_back({mesh.mName.C_Str(), first_range, count});
    }
    for (unsigned i = 0; i < node.mNumChildren; ++i) this->node(*node.mChildren[i], transform);
  }

 private:
  void add_mesh(const aiMesh& mesh, const glm::mat4& transform, const glm::mat3& normal_matrix) {
    geometry::Mesh& m = out_.mesh;
    ModelStats& stats = out_.stats;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      m.positions.emplace_back(transform * glm::vec4(p.x, p.y, p.z, 1.0f));
      if (mesh.HasNormals()) {
        const aiVector3D& n = mesh.mNormals[v];
        const glm::vec3 normal = normal_matrix * glm::vec3(n.x, n.y, n.z);
        const float length = glm::length(normal);
        m.normals.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f));
      } else {
        m.normals.emplace_back(0.0f, 0.0f, 1.0f);
      }
      m.texcoords.push_back(mesh.HasTextureCoords(0)
                                ? glm::vec2(mesh.mTextureCoords[0][v].x, mesh.mTextureCoords[0][v].y)
                                : glm::vec2(0.0f));
      if (mesh.HasVertexColors(0)) {
        const aiColor4D& c = mesh.mColors[0][v];
        m.colors.emplace_back(c.r, c.g, c.b, c.a);
      } else {
        m.colors.emplace_back(1.0f);
      }
    }
    stats.vertices += mesh.mNumVertices;
    if (mesh.HasTextureCoords(0)) stats.texcoords += mesh.mNumVertices;
    if (mesh.HasNormals()) stats.normals += mesh.mNumVertices;
    any_texcoords_ |= mesh.HasTextureCoords(0);
    any_colors_ |= mesh.HasVertexColors(0);

    std::vector<glm::vec3> polygon;
    std::vector<std::uint32_t> local;
    const std::uint32_t material = mesh.mMaterialIndex;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      const unsigned n = face.mNumIndices;
      if (n == 0) continue;
      const geometry::Primitive type = n == 1   ? geometry::Primitive::points
                                       : n == 2 ? geometry::Primitive::lines
                                                : geometry::Primitive::triangles;
      if (m.ranges.empty() || m.ranges.back().type != type || m.ranges.back().material != material ||
          m.ranges.back().first + m.ranges.back().count != m.indices.size() || new_mesh_) {
        m.begin(type, material);
        new_mesh_ = false;
      }
      if (n <= 2) {
        for (unsigned i = 0; i < n; ++i) m.indices.push_back(base + face.mIndices[i]);
        m.ranges.back().count += n;
        if (n == 1) ++stats.points;
        if (n == 2) {
          ++stats.lines;
          ++stats.line_segments;
        }
        continue;
      }
      polygon.clear();
      for (unsigned i = 0; i < n; ++i) polygon.push_back(m.positions[base + face.mIndices[i]]);
      local.clear();
      triangulate_polygon(polygon, local);
      for (const std::uint32_t i : local) m.indices.push_back(base + face.mIndices[i]);
      m.ranges.back().count += static_cast<std::uint32_t>(local.size());
      stats.faces_by_degree[n] += 1;
      stats.faces += 1;
      stats.triangles += n - 2;
    }
    new_mesh_ = true;
  }

 public:
  bool any_texcoords_ = false, any_colors_ = false;

 private:
  const aiScene& scene_;
  LoadedModel& out_;
  bool new_mesh_ = true;
};

}  // namespace

Result<LoadedModel> import_with_assimp(const std::string& path, const std::string& confine_to) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return make_error("no such file", path);
  GLINT_TRY(check_regular_file(path));
  Assimp::Importer importer;
  importer.SetIOHandler(new CheckedIOSystem(confine_to));  // the importer owns it
  // Polygons stay polygons (glint triangulates them); identical vertices are
  // joined so that vertex counts mean what they say.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure | aiProcess_GenSmoothNormals);
  if (scene == nullptr) {
    return make_error("Assimp could not read it: " + quoted_excerpt(importer.GetErrorString(), 200), path);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr) {
    return make_error("Assimp read no complete scene from it (a file with animation or cameras only?)", path);
  }
  LoadedModel out;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
    out.mesh.materials.push_back(convert_material(*scene->mMaterials[i], folder));
  }
  SceneConverter converter(*scene, out);
  converter.node(*scene->mRootNode, glm::mat4(1.0f));
  if (!converter.any_texcoords_) out.mesh.texcoords.clear();
  if (!converter.any_colors_) out.mesh.colors.clear();

  ModelStats& stats = out.stats;
  const aiImporterDesc* description = nullptr;
  const std::string extension = file_extension(path);
  if (!extension.empty()) description = importer.GetImporterInfo(importer.GetImporterIndex(extension.c_str()));
  stats.format = description != nullptr ? description->mName : "Assimp";
  for (const geometry::MeshPart& part : out.mesh.objects) stats.objects.push_back(part.name);
  for (const geometry::MeshPart& part : out.mesh.groups) stats.groups.push_back(part.name);
  for (const geometry::MeshMaterial& m : out.mesh.materials) stats.materials.push_back(m.name);
  if (!out.mesh.positions.empty()) {
    stats.has_bounds = true;
    stats.bounds_min = stats.bounds_max = out.mesh.positions.front();
    for (const glm::vec3& p : out.mesh.positions) {
      stats.bounds_min = glm::min(stats.bounds_min, p);
      stats.bounds_max = glm::max(stats.bounds_max, p);
    }
  }
  for (const geometry::MeshMaterial& m : out.mesh.materials) {
    for (const auto& [key, map] : m.maps) {
      if (map.file.empty() || map.file[0] == '*') continue;  // "*0": embedded in the model file
      const std::string texture = "texture " + quote(map.file) + " (" + key + " of material " + quote(m.name) + ")";
      if (!confine_to.empty() && !is_inside_folder(map.file, confine_to))
        return make_error(texture + " " + outside_confinement(confine_to, folder.string(), "the model's folder"), path);
      if (!std::filesystem::exists(map.file, ec)) {
        stats.warnings.push_back(path + ": " + texture + " not found");
      } else if (Status readable = check_regular_file(map.file); !readable) {
        stats.warnings.push_back(path + ": " + texture + ": " + readable.error().what);
      }
    }
  }
  return out;
}

Result<LoadedModel> load_model(const std::string& path, const LoadOptions& options) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string own_folder = folder.empty() ? "." : folder;
  const std::string confine_to = !options.confine               ? ""
                                 : options.confine_root.empty() ? own_folder
                                                                : options.confine_root;
  if (!confine_to.empty() && !is_inside_folder(path, confine_to))
    return make_error(outside_confinement(confine_to, own_folder, "the model's folder"), path);
  if (file_extension(path) != ".obj") return import_with_assimp(path, confine_to);
  ObjOptions obj = options.obj;
  obj.confine_to = confine_to;
  Result<ObjModel> model = read_obj(path, obj);
  if (!model) return model.error();
  LoadedModel out;
  out.stats = obj_stats(*model);
  out.mesh = to_mesh(*model, &out.stats.warnings);
  return out;
}

}  // namespace glint::io
