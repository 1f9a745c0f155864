// A structure-aware mutator for the JSON readers: most mutations parse the input and change one
// value the way a designer's typo or a generator's bug would (a coordinate nudged by 1e-12 or
// scaled by 1e6, made 0, huge or denormal, copied from another number or point; a member
// removed), then write it back; the rest are libFuzzer's own byte mutations (with the
// dictionary), so malformed text is still explored. Including this header in a target defines
// LLVMFuzzerCustomMutator for it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace slasim::fuzz {

using ojson = nlohmann::ordered_json;

inline void collect(ojson& j, std::vector<ojson*>& numbers, std::vector<ojson*>& triples, std::vector<ojson*>& objects) {
  if (j.is_number()) numbers.push_back(&j);
  if (j.is_array() && j.size() == 3) triples.push_back(&j);
  if (j.is_object() && !j.empty()) objects.push_back(&j);
  if (j.is_structured())
    for (auto& child : j) collect(child, numbers, triples, objects);
}

inline double mutatedNumber(double v, const std::vector<ojson*>& numbers, std::mt19937& rng) {
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  static const double kSpecial[] = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, 5e-324, 2.2250738585072014e-308, 1e-9, 1e-6,
                                    1e6, 1e9, 1e16, 1e150, 1e300, 1.7976931348623157e308, -1.7976931348623157e308,
                                    2147483647.0, 2147483648.0, 100000.0, 10000.0, 45.0, 44.999999999, 100.0};
  switch (pick(8)) {
    case 0: return v * (1.0 + std::ldexp(1.0, -static_cast<int>(10 + pick(43))) * (rng() & 1 ? 1 : -1));  // a rounding-level nudge
    case 1: return v + std::pow(10.0, -static_cast<double>(pick(13))) * (rng() & 1 ? 1 : -1);        // a small shift
    case 2: return v * std::pow(10.0, static_cast<double>(static_cast<int>(pick(25)) - 12));          // a unit slip
    case 3: return -v;
    case 4: return kSpecial[pick(sizeof kSpecial / sizeof kSpecial[0])];
    case 5: return numbers[pick(numbers.size())]->get<double>();  // another number's value
    case 6: return std::nextafter(v, rng() & 1 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
    default: return std::round(v * 4.0) / 4.0 + static_cast<double>(static_cast<int>(pick(21)) - 10);
  }
}

inline std::size_t mutateJson(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed) {
  std::mt19937 rng(seed);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  if (pick(4) == 0) return LLVMFuzzerMutate(data, size, max_size);
  ojson j = ojson::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return LLVMFuzzerMutate(data, size, max_size);
  std::vector<ojson*> numbers, triples, objects;
  collect(j, numbers, triples, objects);
  const std::size_t changes = 1 + (pick(3) == 0 ? pick(3) : 0);
  for (std::size_t c = 0; c < changes; ++c) {
    const std::size_t op = pick(10);
    if (op < 7 && !numbers.empty()) {
      ojson* n = numbers[pick(numbers.size())];
      const double v = mutatedNumber(n->get<double>(), numbers, rng);
      if (std::isfinite(v)) *n = v;
    } else if (op < 9 && triples.size() >= 2) {
      ojson* to = triples[pick(triples.size())];
      const ojson from = *triples[pick(triples.size())];
      *to = from;  // one point onto another: coincident joints
      numbers.clear(), triples.clear(), objects.clear();
      collect(j, numbers, triples, objects);
    } else if (!objects.empty()) {
      ojson* o = objects[pick(objects.size())];
      auto it = o->begin();
      std::advance(it, static_cast<long>(pick(o->size())));
      o->erase(it.key());
      numbers.clear(), triples.clear(), objects.clear();
      collect(j, numbers, triples, objects);
    }
  }
  const std::string text = j.dump(pick(2) ? -1 : 2, ' ', false, ojson::error_handler_t::ignore);
  if (text.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, text.data(), text.size());
  return text.size();
}

}  // namespace slasim::fuzz

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned int seed) {
  return slasim::fuzz::mutateJson(data, size, max_size, seed);
}
