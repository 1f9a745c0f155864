#include "slasim/serve/plots_history.hpp"

#include <random>

#include <fmt/format.h>

namespace slasim::serve {

PlotsHistory::PlotsHistory(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity) {
  std::random_device random;
  token_ = fmt::format("{:08x}{:08x}", random(), random());
}

std::string PlotsHistory::keep(std::vector<PlotText> plots) {
  auto kept = std::make_shared<const std::vector<PlotText>>(std::move(plots));
  const std::lock_guard<std::mutex> lock(mutex_);
  std::string id = fmt::format("{}-{}", token_, ++last_);
  entries_.push_front({id, std::move(kept)});
  if (entries_.size() > capacity_) entries_.pop_back();
  return id;
}

std::shared_ptr<const std::vector<PlotText>> PlotsHistory::find(const std::string& id) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Entry& e : entries_)
    if (e.id == id) return e.plots;
  return nullptr;
}

namespace {

std::vector<std::string_view> splitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t from = 0;
  for (std::size_t at = text.find('\n'); at != std::string_view::npos; at = text.find('\n', from)) {
    lines.push_back(text.substr(from, at - from));
    from = at + 1;
  }
  lines.push_back(text.substr(from));  // after the last newline: empty for a text that ends with one
  return lines;
}

}  // namespace

std::optional<std::vector<std::pair<std::size_t, std::string_view>>> changedLines(std::string_view before,
                                                                                  std::string_view after) {
  const std::vector<std::string_view> old_lines = splitLines(before), new_lines = splitLines(after);
  if (old_lines.size() != new_lines.size()) return std::nullopt;
  std::vector<std::pair<std::size_t, std::string_view>> changed;
  for (std::size_t i = 0; i < new_lines.size(); ++i)
    if (old_lines[i] != new_lines[i]) changed.emplace_back(i, new_lines[i]);
  return changed;
}

}  // namespace slasim::serve
