// The table that src/serve/embed_files.cmake generates at build time from web/* and the seed
// design: each file's path relative to the source tree and its bytes.
#pragma once

#include <cstddef>
#include <string_view>

namespace slasim::serve {

struct EmbeddedFile {
  std::string_view name;  // "web/index.html", "examples/fsae_baseline.json"
  const char* data;
  std::size_t size;
};

extern const EmbeddedFile kEmbeddedFiles[];
extern const std::size_t kEmbeddedFileCount;

}  // namespace slasim::serve
