#include <glint/scene/params.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include <glint/core/text.h>

namespace glint::scene {
namespace {

std::string format_number(double v) {
  std::ostringstream out;
  out.precision(15);
  out << v;
  return out.str();
}

Error expected(const std::string& path, const std::string& what, const Json& got) {
  return make_error("expected " + what + ", got " + describe_json(got), path);
}

std::string range_text(double min, double max, bool min_exclusive, const char* noun) {
  const bool has_min = min > -1e299, has_max = max < 1e299;
  std::string text = noun;
  if (has_min && has_max && !min_exclusive)
    return text + " in [" + format_number(min) + ", " + format_number(max) + "]";
  if (has_min && has_max) return text + " in (" + format_number(min) + ", " + format_number(max) + "]";
  if (has_min) return text + (min_exclusive ? " > " : " >= ") + format_number(min);
  if (has_max) return text + " <= " + format_number(max);
  return text;
}

}  // namespace

std::string describe_json(const Json& value) {
  if (value.is_string()) return double_quoted_excerpt(value.get_ref<const std::string&>());
  if (value.is_number_float()) return format_number(value.get<double>());
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  if (value.is_object()) return "an object";
  if (value.is_null()) return "null";
  return value.dump();
}

std::string key_in_path(const std::string& key) {
  constexpr std::size_t longest_plain = 80;
  const bool plain = !key.empty() && key.size() <= longest_plain && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return plain ? key : double_quoted_excerpt(key);
}

std::string join_choices(const std::vector<std::string>& choices) {
  std::string text;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) text += i + 1 == choices.size() ? " or " : ", ";
    text += "\"" + choices[i] + "\"";
  }
  return text;
}

Result<ParamValue> validate_param(const ParamSpec& spec, const Json& value, const std::string& path) {
  switch (spec.kind) {
    case ParamKind::integer: {
      const bool min_only = spec.max >= 1e299;
      const std::string lower = range_text(spec.min, 1e300, false, "an integer");
      if (!value.is_number()) return expected(path, lower, value);
      const double v = value.get<double>();
      if (!std::isfinite(v) || std::floor(v) != v || v < spec.min) return expected(path, lower, value);
      if (v > spec.max)
        return expected(path, min_only ? lower : range_text(-1e300, spec.max, false, "an integer"), value);
      return ParamValue{static_cast<std::int64_t>(v)};
    }
    case ParamKind::number: {
      const std::string what = range_text(spec.min, spec.max, spec.min_exclusive, "a number");
      if (!value.is_number()) return expected(path, what, value);
      const double v = value.get<double>();
      if (!std::isfinite(v) || v < spec.min || (spec.min_exclusive && v == spec.min) || v > spec.max)
        return expected(path, what, value);
      return ParamValue{v};
    }
    case ParamKind::boolean:
      if (!value.is_boolean()) return expected(path, "true or false", value);
      return ParamValue{value.get<bool>()};
    case ParamKind::choice:
      if (value.is_string()) {
        const auto s = value.get<std::string>();
        const auto found = std::find(spec.choices.begin(), spec.choices.end(), s);
        if (found != spec.choices.end()) {
          const auto index = std::size_t(found - spec.choices.begin());
          return ParamValue{ChoiceValue{s, index < spec.choice_values.size() ? spec.choice_values[index] : int(index)}};
        }
      }
      return expected(path, "one of " + join_choices(spec.choices), value);
    case ParamKind::vector: {
      std::string lengths;
      for (std::size_t i = 0; i < spec.lengths.size(); ++i) {
        if (i > 0) lengths.append(" or ");
        lengths.append(std::to_string(spec.lengths[i]));
      }
      const std::string what = "an array of " + lengths + " numbers";
      if (!value.is_array() ||
          std::find(spec.lengths.begin(), spec.lengths.end(), int(value.size())) == spec.lengths.end())
        return expected(path, what, value);
      std::vector<double> out;
      for (std::size_t i = 0; i < value.size(); ++i) {
        const Json& item = value[i];
        if (!item.is_number() || !std::isfinite(item.get<double>()))
          return expected(path + "[" + std::to_string(i) + "]", "a finite number", item);
        const double v = item.get<double>();
        if (v < spec.min || v > spec.max)
          return expected(path + "[" + std::to_string(i) + "]", range_text(spec.min, spec.max, false, "a number"),
                          item);
        out.push_back(v);
      }
      return ParamValue{out};
    }
    case ParamKind::string:
      if (!value.is_string() || value.get<std::string>().empty()) return expected(path, "a non-empty string", value);
      return ParamValue{value.get<std::string>()};
    case ParamKind::json: return ParamValue{value};
  }
  return make_error("unknown parameter kind", path);
}

Result<Json> param_from_text(const ParamSpec& spec, const std::string& text) {
  switch (spec.kind) {
    case ParamKind::choice:
    case ParamKind::string: return Json(text);
    case ParamKind::vector: {
      Json array = Json::array();
      std::stringstream in(text);
      std::string item;
      while (std::getline(in, item, ',')) {
        auto parsed = Json::parse(item, nullptr, false);
        array.push_back(parsed.is_discarded() ? Json(item) : parsed);
      }
      return array;
    }
    default: {
      auto parsed = Json::parse(text, nullptr, false);
      if (parsed.is_discarded()) return Json(text);
      return parsed;
    }
  }
}

Result<FieldReader> FieldReader::open(const Json& object, std::string path) {
  if (!object.is_object()) return expected(path.empty() ? "scene" : path, "an object", object);
  FieldReader reader;
  reader.object_ = &object;
  reader.path_ = std::move(path);
  return reader;
}

std::string FieldReader::path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

const Json* FieldReader::take(const std::string& key) {
  auto it = object_->find(key);
  if (it == object_->end()) return nullptr;
  used_.push_back(key);
  return &*it;
}

Status FieldReader::number(const std::string& key, double& out, double min, double max, bool min_exclusive) {
  const Json* value = take(key);
  if (value == nullptr) return {};
  ParamSpec spec{key, ParamKind::number, nullptr, min, max, min_exclusive, {}, {}, {}};
  auto checked = validate_param(spec, *value, path_of(key));
  if (!checked) return checked.error();
  out = std::get<double>(*checked);
  return {};
}

Status FieldReader::number(const std::string& key, float& out, double min, double max, bool min_exclusive) {
  double v = out;
  GLINT_TRY(number(key, v, min, max, min_exclusive));
  out = static_cast<float>(v);
  return {};
}

Status FieldReader::integer(const std::string& key, int& out, int min, int max) {
  const Json* value = take(key);
  if (value == nullptr) return {};
  ParamSpec spec{key, ParamKind::integer, nullptr, double(min), double(max), false, {}, {}, {}};
  auto checked = validate_param(spec, *value, path_of(key));
  if (!checked) return checked.error();
  out = static_cast<int>(std::get<std::int64_t>(*checked));
  return {};
}

Status FieldReader::boolean(const std::string& key, bool& out) {
  const Json* value = take(key);
  if (value == nullptr) return {};
  if (!value->is_boolean()) return expected(path_of(key), "true or false", *value);
  out = value->get<bool>();
  return {};
}

Status FieldReader::string(const std::string& key, std::string& out) {
  const Json* value = take(key);
  if (value == nullptr) return {};
  if (!value->is_string()) return expected(path_of(key), "a string", *value);
  out = value->get<std::string>();
  return {};
}

Status FieldReader::vec4(const std::string& key, std::vector<float>& out, std::vector<int> lengths) {
  const Json* value = take(key);
  if (value == nullptr) return {};
  // Read into floats, and squared in lighting (distances, attenuation): a
  // bound far inside float's range keeps finite input from giving inf or NaN.
  ParamSpec spec{key, ParamKind::vector, nullptr, -1e15, 1e15, false, {}, std::move(lengths), {}};
  auto checked = validate_param(spec, *value, path_of(key));
  if (!checked) return checked.error();
  out.clear();
  for (double v : std::get<std::vector<double>>(*checked)) out.push_back(static_cast<float>(v));
  return {};
}

Status FieldReader::finish() const {
  for (auto it = object_->begin(); it != object_->end(); ++it) {
    if (std::find(used_.begin(), used_.end(), it.key()) == used_.end())
      return make_error("unknown key " + double_quoted_excerpt(it.key()), path_of(key_in_path(it.key())));
  }
  return {};
}

}  // namespace glint::scene
