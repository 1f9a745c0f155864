// The strict JSON reader under every input file and request body (slasim/io/json_reader.hpp).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "slasim/io/input_error.hpp"
#include "slasim/io/json_reader.hpp"

namespace slasim::io {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseJsonText(text, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for " << text.substr(0, 80);
  return "";
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(JsonReader, NestingUpToTheLimitIsRead) {
  EXPECT_NO_THROW(parseJsonText(nested(kMaxJsonDepth), "ok.json"));
  EXPECT_NO_THROW(parseJsonText("{\"a\": " + nested(kMaxJsonDepth - 1) + "}", "ok.json"));
}

TEST(JsonReader, NestingBeyondTheLimitIsOneLineNamingWhere) {
  const std::string m = errorOf("{\"design\": {\"name\": " + nested(100000) + "}}");
  EXPECT_EQ(m.rfind("bad.json: design.name[0][0]", 0), 0u) << m;
  EXPECT_NE(m.find("nested deeper than 64 levels"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos);
  EXPECT_LT(m.size(), 200u) << "the field path is cut short";
  EXPECT_NE(errorOf(nested(kMaxJsonDepth + 1)).find("nested deeper than 64"), std::string::npos);
}

// Issue 19: a 16 MiB file of brackets took 9.6 s and 1.4 GB to refuse. It is refused at its
// 65th byte now; the test checks the outcome (the time is printed, not asserted).
TEST(JsonReader, AFileOfBracketsIsRefusedWithoutReadingItAll) {
  const std::string path = testing::TempDir() + "/brackets.json";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string((std::size_t{16} << 20) - 1, '[');
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    parseJsonFile(path);
    ADD_FAILURE() << "a file of brackets was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 64 levels"), std::string::npos) << e.what();
  }
  std::printf("16 MiB of brackets refused in %.1f ms\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  std::remove(path.c_str());
}

TEST(JsonReader, DuplicateKeysAreNamedByTheirPath) {
  EXPECT_EQ(errorOf("{\"a\": {\"b\": 1, \"b\": 2}}"), "bad.json: a.b: key given twice");
}

}  // namespace
}  // namespace slasim::io
