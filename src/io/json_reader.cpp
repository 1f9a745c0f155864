#include "slasim/io/json_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace slasim::io {

std::string typeName(const json& j) {
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  if (j.is_array()) return "an array";
  return "an object";
}

namespace {

std::string withoutPrefix(const std::string& what) {
  const auto pos = what.find("] ");
  return pos == std::string::npos ? what : what.substr(pos + 2);
}

// "line L, column C" of the first occurrence of `token` in `text`.
std::string locate(const std::string& text, const std::string& token) {
  const auto at = token.empty() ? std::string::npos : text.find(token);
  if (at == std::string::npos) return "";
  const auto line_start = text.rfind('\n', at);
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  const auto column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
  return fmt::format("line {}, column {}", line, column);
}

}  // namespace

json parseJsonText(const std::string& text, const std::string& path) {
  // Track the keys of each open object to reject duplicates, which nlohmann silently merges,
  // and where each open object or array sits, to name a duplicate by its whole field path.
  struct Open {
    bool array = false;
    std::set<std::string> keys;
    std::string key;  // the object's current key
    int index = -1;   // the array's current element
  };
  std::vector<Open> open;
  std::string duplicate;
  auto pathOf = [&]() {
    std::string p;
    for (const Open& o : open) {
      if (o.array) p += fmt::format("[{}]", o.index);
      else if (!o.key.empty()) p += (p.empty() ? "" : ".") + o.key;
    }
    return p;
  };
  auto element = [&] {
    if (!open.empty() && open.back().array) ++open.back().index;
  };
  auto callback = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        element();
        // Refused as soon as it is seen: a file of brackets costs its first 65 bytes, and no
        // value that reaches a writer is deep enough for its recursion to overflow the stack.
        if (open.size() == kMaxJsonDepth) {
          std::string where = pathOf();
          if (where.size() > 60) where = where.substr(0, 60) + "...";
          throw InputError(path, where, fmt::format("nested deeper than {} levels (arrays and objects)", kMaxJsonDepth));
        }
        open.push_back({event == json::parse_event_t::array_start, {}, "", -1});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end: open.pop_back(); break;
      case json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        open.back().key = key;
        if (!open.back().keys.insert(key).second && duplicate.empty()) duplicate = pathOf();
        break;
      }
      case json::parse_event_t::value: element(); break;
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, callback, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    throw InputError(path, "", "malformed JSON: " + withoutPrefix(e.what()));
  } catch (const json::out_of_range& e) {
    // A number too large for a double (1e999): nlohmann names the token but not its place.
    std::string what = withoutPrefix(e.what());
    const auto quote = what.find('\'');
    const std::string token = quote == std::string::npos ? "" : what.substr(quote + 1, what.rfind('\'') - quote - 1);
    throw InputError(path, locate(text, token), what + " (not a finite number)");
  }
  if (!duplicate.empty()) throw InputError(path, duplicate, "key given twice");
  return j;
}

json parseJsonFile(const std::string& path) {
  // Design and targets files are a few kB. The cap is enforced while reading, not from the
  // file's size: devices such as /dev/zero report size 0 and never end.
  constexpr std::size_t kMaxBytes = std::size_t{16} << 20;
  constexpr std::size_t kChunk = std::size_t{64} << 10;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, "", "cannot open the file");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode))
    throw InputError(path, "", "is a directory, not a design or targets file");

  // Read at most kMaxBytes + 1 bytes: one byte more than allowed tells "too large" from "exactly 16 MiB".
  std::string text;
  while (true) {
    if (text.size() > kMaxBytes) throw InputError(path, "", "is larger than 16 MiB: not a design or targets file");
    const std::size_t have = text.size();
    const std::size_t want = std::min(kChunk, kMaxBytes + 1 - have);
    text.resize(have + want);
    const ssize_t n = ::read(fd, text.data() + have, want);
    const int read_errno = errno;
    text.resize(have + (n > 0 ? static_cast<std::size_t>(n) : 0));
    if (n == 0) break;  // end of file
    if (n < 0 && read_errno == EINTR) continue;
    if (n < 0) throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(read_errno));
  }
  return parseJsonText(text, path);
}

std::string Field::child(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void Field::requireObject() const {
  if (!value_->is_object()) fail("must be an object, not " + typeName(*value_));
}

void Field::allowOnly(std::initializer_list<std::string_view> keys) const {
  requireObject();
  for (const auto& [key, v] : value_->items()) {
    bool known = false;
    for (std::string_view k : keys) known = known || k == key;
    if (!known) {
      std::string list;
      for (std::string_view k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
      throw InputError(*file_, child(key), "unknown key (expected one of: " + list + ")");
    }
  }
}

bool Field::has(std::string_view key) const {
  requireObject();
  return value_->contains(key);
}

Field Field::operator[](std::string_view key) const {
  requireObject();
  const auto it = value_->find(key);
  if (it == value_->end()) throw InputError(*file_, child(key), "missing");
  return Field(*file_, *it, child(key));
}

std::optional<Field> Field::optional(std::string_view key) const {
  requireObject();
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return Field(*file_, *it, child(key));
}

std::size_t Field::arraySize() const {
  if (!value_->is_array()) fail("must be an array, not " + typeName(*value_));
  return value_->size();
}

Field Field::at(std::size_t index) const {
  arraySize();
  return Field(*file_, (*value_)[index], fmt::format("{}[{}]", path_, index));
}

double Field::number() const {
  if (!value_->is_number()) fail("must be a number, not " + typeName(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be a finite number");
  return v;
}

double Field::positiveNumber() const {
  const double v = number();
  if (!(v > 0.0)) fail(fmt::format("must be positive, not {:g}", v));
  return v;
}

namespace {

double converted(const Field& f, double v, double factor) {
  const double x = v * factor;
  if (!std::isfinite(x)) f.fail(fmt::format("{:g} is too large to convert to the design's unit", v));
  return x;
}

}  // namespace

double Field::numberIn(double factor) const { return converted(*this, number(), factor); }

double Field::positiveNumberIn(double factor) const { return converted(*this, positiveNumber(), factor); }

int Field::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 2e9) fail(fmt::format("must be a whole number, not {:g}", v));
  return static_cast<int>(v);
}

std::string Field::string() const {
  if (!value_->is_string()) fail("must be a string, not " + typeName(*value_));
  return value_->get<std::string>();
}

std::string Field::word(std::initializer_list<std::string_view> words) const {
  return word(std::vector<std::string_view>(words));
}

std::string Field::word(const std::vector<std::string_view>& words) const {
  const std::string s = string();
  std::string list;
  for (std::string_view w : words) {
    if (w == s) return s;
    list += (list.empty() ? "\"" : ", \"") + std::string(w) + "\"";
  }
  fail("\"" + s + "\" is not one of " + list);
}

}  // namespace slasim::io
