#pragma once
// Sums whose bits do not depend on the thread count: fixed blocks summed in parallel, then the
// block sums added in order.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace clod {

/// `parallel_min`: the fewest terms worth a thread team.
template <typename Term>
double deterministic_sum(std::size_t n, Term&& term, std::int64_t parallel_min = 1 << 16) {
  constexpr std::size_t kBlock = 2048;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static) if (static_cast <std::int64_t>(n) >= parallel_min)
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0.0;
    const std::size_t end = (b + 1) * kBlock < n ? (b + 1) * kBlock : n;
    for (std::size_t k = b * kBlock; k < end; ++k) {
      s += term(k);
    }
    partial[b] = s;
  }
  double total = 0.0;
  for (double s : partial) {
    total += s;
  }
  return total;
}

}  // namespace clod
