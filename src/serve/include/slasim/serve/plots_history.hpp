// The plots of the last replies to POST /api/plots, so that the page, which names the reply it
// shows, is sent only the lines of each plot that changed since. The renderer writes one
// element per line, and an edit moves a curve: the baseline's whole reply is 124 kB, the one
// with the lines a 0.01 in edit changed 55 kB, and the page reads it sooner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace slasim::serve {

struct PlotText {
  std::string id;   // the plot's id ("plot-camber")
  std::string svg;  // its whole SVG text, as drawn for that reply (sent whole or as changed lines)
};

class PlotsHistory {
 public:
  explicit PlotsHistory(std::size_t capacity = 8);

  // Keeps the plots of a reply in place of the oldest kept; the id the reply is known by: a
  // token drawn when the server starts and the reply's number ("5f0c9a2e17d3b4a1-12"), so that a
  // page that outlived an earlier server never names a reply of this one.
  // Safe to call from several threads.
  std::string keep(std::vector<PlotText> plots);
  // The plots of reply `id` while they are kept (a page open for long, or one of several, may
  // name a reply gone: it is then sent whole plots); null for an id not kept.
  std::shared_ptr<const std::vector<PlotText>> find(const std::string& id) const;

 private:
  struct Entry {
    std::string id;
    std::shared_ptr<const std::vector<PlotText>> plots;
  };
  std::size_t capacity_;
  std::string token_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // the newest first
  std::uint64_t last_ = 0;
};

// The lines of `after` that differ from the same line of `before`, by their index (from 0), each
// without its newline; nullopt when the two have not the same number of lines (a tick or a
// legend entry more: the plot is sent whole).
std::optional<std::vector<std::pair<std::size_t, std::string_view>>> changedLines(std::string_view before,
                                                                                  std::string_view after);

}  // namespace slasim::serve
