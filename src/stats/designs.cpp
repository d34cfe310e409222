#include "stats/designs.hpp"

#include <stdexcept>
#include <string>

namespace clod::stats {

namespace {

/// The generator rows of Plackett & Burman (1946), as printed there (+ = high, - = low).
const char* generator(int runs) {
  switch (runs) {
    case 8:
      return "+++-+--";
    case 12:
      return "++-+++---+-";
    case 16:
      return "++++-+-++--+---";
    case 20:
      return "++--++++-+-+----++-";
    case 24:
      return "+++++-+-++--++--+-+----";
    default:
      return nullptr;
  }
}

}  // namespace

DesignMatrix plackett_burman(int runs, int factors) {
  const char* g = generator(runs);
  if (g == nullptr) {
    throw std::invalid_argument("Plackett-Burman designs here have 8, 12, 16, 20 or 24 runs, not " +
                                std::to_string(runs));
  }
  if (factors < 1 || factors > runs - 1) {
    throw std::invalid_argument("a Plackett-Burman design of " + std::to_string(runs) +
                                " runs holds 1 to " + std::to_string(runs - 1) + " factors");
  }
  const int n = runs - 1;
  DesignMatrix d(static_cast<std::size_t>(runs),
                 std::vector<double>(static_cast<std::size_t>(factors), -1.0));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < factors; ++c) {
      // Row r is the generator shifted r places to the right: element c comes from c - r.
      const int k = ((c - r) % n + n) % n;
      d[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = g[k] == '+' ? 1.0 : -1.0;
    }
  }
  return d;
}

int plackett_burman_runs(int factors) {
  for (int runs : {8, 12, 16, 20, 24}) {
    if (factors <= runs - 1) {
      return runs;
    }
  }
  throw std::invalid_argument("more than 23 factors for a Plackett-Burman design");
}

DesignMatrix box_behnken(int factors, int centre_points) {
  if (factors < 3 || factors > 5) {
    throw std::invalid_argument("Box-Behnken designs here have 3, 4 or 5 factors, not " +
                                std::to_string(factors));
  }
  if (centre_points < 0) {
    throw std::invalid_argument("centre points must be >= 0");
  }
  const auto k = static_cast<std::size_t>(factors);
  DesignMatrix d;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = i + 1; j < k; ++j) {
      for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {-1.0, 1.0}, {1.0, 1.0}}) {
        std::vector<double> row(k, 0.0);
        row[i] = a;
        row[j] = b;
        d.push_back(row);
      }
    }
  }
  for (int c = 0; c < centre_points; ++c) {
    d.emplace_back(k, 0.0);
  }
  return d;
}

int box_behnken_centre_points(int factors) { return factors == 5 ? 6 : 3; }

DesignMatrix three_level_factorial(int factors, int centre_points) {
  if (factors < 1 || factors > 6) {
    throw std::invalid_argument("a 3^k factorial here has 1 to 6 factors");
  }
  const auto k = static_cast<std::size_t>(factors);
  std::size_t n = 1;
  for (std::size_t i = 0; i < k; ++i) {
    n *= 3;
  }
  DesignMatrix d;
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<double> row(k);
    std::size_t x = r;
    for (std::size_t c = k; c-- > 0;) {
      row[c] = static_cast<double>(x % 3) - 1.0;
      x /= 3;
    }
    d.push_back(row);
  }
  for (int c = 1; c < centre_points; ++c) {
    d.emplace_back(k, 0.0);
  }
  return d;
}

}  // namespace clod::stats
