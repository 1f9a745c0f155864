#include "slasim/io/number_text.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace slasim::io {

std::string fixedText(double v, int min_decimals) {
  if (!std::isfinite(v)) return "n/a";
  constexpr double kRoundOffSize = 1e-9;
  constexpr int kSignificant = 3, kMaxDecimals = 8;
  int decimals = min_decimals;
  if (std::abs(v) < kRoundOffSize) {
    v = 0.0;
  } else {
    // The decimals that put three significant digits after the point's leading zeros.
    const int leading = static_cast<int>(std::floor(std::log10(std::abs(v))));
    decimals = std::clamp(kSignificant - 1 - leading, min_decimals, std::max(min_decimals, kMaxDecimals));
  }
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // no "-0.000"
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace slasim::io
