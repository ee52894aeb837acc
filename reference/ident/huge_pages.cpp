#include "reference/ident/detail/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace locoid::detail {

Eigen::MatrixXd huge_page_matrix(Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  // The advice applies to whole 2 MiB pages inside the block malloc returned (large blocks come
  // straight from mmap, not yet touched). Failure (no THP support) only loses the speed-up.
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(M.data());
  const auto end = begin + static_cast<std::uintptr_t>(M.size()) * sizeof(double);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = end & ~(kHugePage - 1);
  if (last > first)
    static_cast<void>(::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE));
  return M;
}

}  // namespace locoid::detail
