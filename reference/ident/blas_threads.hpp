/// @file
/// The BLAS's own threads. identify()'s products are small or thin (q x r blocks, w-row Grams),
/// and OpenBLAS splitting them between threads costs more than it gains: on the 2-core CI
/// machine, identify of the 4e6-sample file (docs/scale.md) took 11.0 s with OpenBLAS's default
/// of one thread per core against 6.9 s with one (and 8.9 against 3.8 s with --threads 2, where
/// locoid's own workers already use the cores).
#pragma once

namespace locoid {

/// The BLAS's thread count now (OpenBLAS).
int blas_threads();

/// Sets the BLAS to one thread unless the user chose a count (OPENBLAS_NUM_THREADS,
/// GOTO_NUM_THREADS or OMP_NUM_THREADS set in the environment, which OpenBLAS reads when it is
/// loaded and which then stands).
void use_one_blas_thread_unless_chosen();

}  // namespace locoid
