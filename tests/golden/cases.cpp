#include "golden/cases.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include <glint/core/file.h>
#include <glint/scene/params.h>

namespace glint::test {
namespace {

using scene::Json;

Status check_keys(const Json& object, const std::set<std::string>& known, const std::string& where) {
  if (!object.is_object()) return make_error("expected an object", where);
  for (const auto& item : object.items())
    if (!known.contains(item.key())) return make_error("unknown key \"" + item.key() + "\"", where);
  return {};
}

Status read_tolerance(const Json& json, const std::string& where, Tolerance& tolerance) {
  GLINT_TRY(check_keys(json, {"mean", "threshold", "share"}, where));
  if (json.contains("mean")) {
    if (!json["mean"].is_number() || json["mean"].get<double>() < 0)
      return make_error("expected a number >= 0", where + ".mean");
    tolerance.max_mean_difference = json["mean"].get<double>();
  }
  if (json.contains("threshold")) {
    if (!json["threshold"].is_number_integer() || json["threshold"].get<int>() < 0)
      return make_error("expected an integer >= 0", where + ".threshold");
    tolerance.pixel_threshold = json["threshold"].get<int>();
  }
  if (json.contains("share")) {
    const Json& share = json["share"];
    if (!share.is_number() || share.get<double>() < 0 || share.get<double>() > 1)
      return make_error("expected a number in [0, 1]", where + ".share");
    tolerance.max_share_over_threshold = share.get<double>();
  }
  return {};
}

Result<GoldenCase> read_case(const Json& json, const std::string& where, const Tolerance& file_tolerance) {
  GLINT_TRY(check_keys(json, {"scene", "reference", "tolerance"}, where));
  GoldenCase golden_case;
  if (!json.contains("scene") || !json["scene"].is_string())
    return make_error("expected a scene file name", where + ".scene");
  golden_case.scene = json["scene"].get<std::string>();
  if (!std::filesystem::is_regular_file(golden_dir() + "/" + golden_case.scene))
    return make_error("no such scene " + golden_dir() + "/" + golden_case.scene, where + ".scene");
  golden_case.name = std::filesystem::path(golden_case.scene).stem().string();
  if (!json.contains("reference") || !json["reference"].is_string() ||
      std::find(reference_kinds.begin(), reference_kinds.end(), json["reference"].get<std::string>()) ==
          reference_kinds.end())
    return make_error("expected \"osmesa\", \"freeglut\" or \"analytic\"", where + ".reference");
  golden_case.reference = json["reference"].get<std::string>();
  golden_case.tolerance = file_tolerance;
  if (json.contains("tolerance"))
    GLINT_TRY(read_tolerance(json["tolerance"], where + ".tolerance", golden_case.tolerance));
  return golden_case;
}

}  // namespace

std::string golden_dir() { return source_dir() + "/tests/golden"; }

Result<std::vector<GoldenCase>> read_cases(const std::string& path) {
  auto text = read_file(path);
  if (!text) return text.error();
  const Json json = Json::parse(*text, nullptr, false);
  if (json.is_discarded()) return make_error("JSON syntax error", path);
  const auto located = [&path](const Error& error) { return with_location(error, path); };
  if (Status keys = check_keys(json, {"tolerance", "cases"}, ""); !keys) return located(keys.error());
  Tolerance file_tolerance;
  if (json.contains("tolerance")) {
    if (Status read = read_tolerance(json["tolerance"], "tolerance", file_tolerance); !read)
      return located(read.error());
  }
  if (!json.contains("cases") || !json["cases"].is_array()) return make_error("expected an array", path + ": cases");
  std::vector<GoldenCase> cases;
  std::set<std::string> names;
  for (std::size_t i = 0; i < json["cases"].size(); ++i) {
    const std::string where = "cases[" + std::to_string(i) + "]";
    auto golden_case = read_case(json["cases"][i], where, file_tolerance);
    if (!golden_case) return located(golden_case.error());
    if (!names.insert(golden_case->name).second)
      return located(make_error("a second case named " + golden_case->name, where + ".scene"));
    cases.push_back(std::move(*golden_case));
  }
  return cases;
}

void PrintTo(const GoldenCase& golden_case, std::ostream* out) {
  *out << golden_case.name << " (" << golden_case.scene << ", " << golden_case.reference << ")";
}

}  // namespace glint::test
