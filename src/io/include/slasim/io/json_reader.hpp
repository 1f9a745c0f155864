// Strict reading of JSON input files: every access names its field path, every problem throws
// an InputError naming the file and that path. Unknown and duplicate keys are errors.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "slasim/io/input_error.hpp"

namespace slasim::io {

using nlohmann::json;

// How deep arrays and objects may nest in any JSON slasim reads (files and request bodies): a
// design or targets file needs 4, a request envelope 5.
inline constexpr std::size_t kMaxJsonDepth = 64;

// Parses a whole file; malformed JSON is reported with its line and column, nesting deeper than
// kMaxJsonDepth with the field where it happens.
json parseJsonFile(const std::string& path);
json parseJsonText(const std::string& text, const std::string& path);

// A JSON value together with the file and field path it came from.
class Field {
 public:
  Field(const std::string& file, const json& value, std::string path = "")
      : file_(&file), value_(&value), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  const json& raw() const { return *value_; }
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(*file_, path_, problem); }

  // Object access. `allowOnly` rejects any key not listed.
  void allowOnly(std::initializer_list<std::string_view> keys) const;
  bool has(std::string_view key) const;
  Field operator[](std::string_view key) const;             // required member
  std::optional<Field> optional(std::string_view key) const;  // absent -> empty
  Field at(std::size_t index) const;                          // array element

  void requireObject() const;
  std::size_t arraySize() const;  // requires an array
  double number() const;          // finite number
  double positiveNumber() const;  // finite and > 0
  // The number times a unit's `factor`, which must stay finite: a number near the largest a
  // double holds, in inches, overflows in millimetres.
  double numberIn(double factor) const;
  double positiveNumberIn(double factor) const;
  int integer() const;            // whole number in int range
  std::string string() const;

  // A string that must be one of `words`.
  std::string word(std::initializer_list<std::string_view> words) const;
  std::string word(const std::vector<std::string_view>& words) const;

 private:
  std::string child(std::string_view key) const;
  const std::string* file_;
  const json* value_;
  std::string path_;
};

std::string typeName(const json& j);

}  // namespace slasim::io
