#pragma once
// Typed, validated parameters: the one place where a scene key's value (or a
// command-line flag of the same name) is checked against what it must be.
// Object types declare their parameters with ParamSpec; the scene loader and
// `glint mesh` validate through the same code, so errors read the same.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include <glint/core/result.h>

namespace glint::scene {

using Json = nlohmann::json;

enum class ParamKind {
  integer,  // a whole number in [min, max]
  number,   // a finite number in [min, max] (or (min, max] with min_exclusive)
  boolean,
  choice,  // one of `choices`
  vector,  // an array of numbers with one of the lengths in `lengths`
  string,
  json,  // any JSON value, validated by the object type itself
};

// A choice's names and the enum values they stand for, in the order help lists them.
template <class Enum>
using Choices = std::vector<std::pair<std::string, Enum>>;

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::number;
  Json default_value;  // null: required
  double min = -1e300, max = 1e300;
  bool min_exclusive = false;
  std::vector<std::string> choices;
  std::vector<int> lengths;
  std::string help;
  // A choice's enum values, one per name in `choices` (see choice_param).
  std::vector<int> choice_values{};
};

// A choice parameter whose validated value is one of an enum's values.
template <class Enum>
ParamSpec choice_param(std::string name, const std::string& default_name, const Choices<Enum>& options,
                       std::string help) {
  ParamSpec spec{std::move(name), ParamKind::choice, default_name, 0, 0, false, {}, {}, std::move(help), {}};
  for (const auto& [option_name, value] : options) {
    spec.choices.push_back(option_name);
    spec.choice_values.push_back(static_cast<int>(value));
  }
  return spec;
}

// A validated choice: the name as written and the enum value it stands for.
struct ChoiceValue {
  std::string name;
  int value = 0;
};

using ParamValue = std::variant<std::int64_t, double, bool, std::string, std::vector<double>, Json, ChoiceValue>;

// Validated values by parameter name; every declared parameter is present.
class ParamValues {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  [[nodiscard]] std::int64_t integer(const std::string& name) const { return std::get<std::int64_t>(values_.at(name)); }
  [[nodiscard]] double number(const std::string& name) const { return std::get<double>(values_.at(name)); }
  [[nodiscard]] bool boolean(const std::string& name) const { return std::get<bool>(values_.at(name)); }
  // A string parameter, or a choice's name.
  [[nodiscard]] const std::string& string(const std::string& name) const {
    const ParamValue& value = values_.at(name);
    if (const auto* choice = std::get_if<ChoiceValue>(&value)) return choice->name;
    return std::get<std::string>(value);
  }
  // A choice declared with choice_param<Enum>, as its enum value.
  template <class Enum>
  [[nodiscard]] Enum choice(const std::string& name) const {
    return static_cast<Enum>(std::get<ChoiceValue>(values_.at(name)).value);
  }
  [[nodiscard]] const std::vector<double>& vector(const std::string& name) const {
    return std::get<std::vector<double>>(values_.at(name));
  }
  [[nodiscard]] const Json& json(const std::string& name) const { return std::get<Json>(values_.at(name)); }

 private:
  std::map<std::string, ParamValue> values_;
};

// Describes a JSON value for an error message ("1.5", "\"abc\"", "an array").
std::string describe_json(const Json& value);

// Validates one value against its spec; errors have where = `path`.
Result<ParamValue> validate_param(const ParamSpec& spec, const Json& value, const std::string& path);

// Parses a command-line flag's text as the JSON value the spec expects
// ("1,2,3" for vectors, bare words for choices and strings).
Result<Json> param_from_text(const ParamSpec& spec, const std::string& text);

// Reads a JSON object's fields, remembering which were used, so that unknown
// keys can be reported. Every error names the key's full path.
class FieldReader {
 public:
  // Fails unless `object` is a JSON object.
  static Result<FieldReader> open(const Json& object, std::string path);

  [[nodiscard]] bool has(const std::string& key) const { return object_->contains(key); }
  [[nodiscard]] std::string path_of(const std::string& key) const;
  // The raw value of a key (marked used), or nullptr when absent.
  const Json* take(const std::string& key);

  Status number(const std::string& key, float& out, double min = -1e300, double max = 1e300,
                bool min_exclusive = false);
  Status number(const std::string& key, double& out, double min = -1e300, double max = 1e300,
                bool min_exclusive = false);
  Status integer(const std::string& key, int& out, int min, int max);
  Status boolean(const std::string& key, bool& out);
  Status string(const std::string& key, std::string& out);
  // A 3- or 4-component vector; 3 components get `fourth` as w.
  Status vec4(const std::string& key, std::vector<float>& out, std::vector<int> lengths);
  template <class Enum>
  Status choice(const std::string& key, Enum& out, const Choices<Enum>& options);

  // Fails if the object has keys that were never read.
  Status finish() const;

 private:
  const Json* object_ = nullptr;
  std::string path_;
  std::vector<std::string> used_;
};

std::string join_choices(const std::vector<std::string>& choices);

// A key as it appears in a key path: as written when it is a short name of
// letters, digits, '_' and '-'; otherwise quoted, escaped and cut (quoted_excerpt).
std::string key_in_path(const std::string& key);

template <class Enum>
Status FieldReader::choice(const std::string& key, Enum& out, const Choices<Enum>& options) {
  const Json* value = take(key);
  if (value == nullptr) return {};
  std::vector<std::string> names;
  for (const auto& [name, option] : options) {
    names.push_back(name);
    if (value->is_string() && value->get<std::string>() == name) {
      out = option;
      return {};
    }
  }
  return make_error("expected one of " + join_choices(names) + ", got " + describe_json(*value), path_of(key));
}

}  // namespace glint::scene
