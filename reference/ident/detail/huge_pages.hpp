/// @file
/// Large work matrices backed by transparent huge pages. On first write every 4 KiB page costs a
/// page fault; on the paravirtualized machines CI runs on, faulting in the K x r Hankel matrix of
/// the dense strategy took about as long as its QR. With 2 MiB pages there are 512x fewer faults.
#pragma once

#include <Eigen/Core>

namespace locoid::detail {

/// An uninitialized rows x cols matrix whose storage the kernel is asked (madvise
/// MADV_HUGEPAGE) to back with huge pages; a plain matrix where that is not possible. Only
/// worthwhile for matrices of many MiB that are written right away.
Eigen::MatrixXd huge_page_matrix(Eigen::Index rows, Eigen::Index cols);

}  // namespace locoid::detail
