#include "reference/ident/detail/identify_checks.hpp"

#include <stdexcept>
#include <string>

#include "reference/ident/detail/message_text.hpp"
#include "reference/ident/experiment_checks.hpp"
#include "reference/ident/hankel.hpp"

namespace locoid::detail {
namespace {

std::string str(Eigen::Index v) { return std::to_string(v); }

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("identify: " + what);
}

}  // namespace

void check_experiments(std::span<const Experiment> experiments) {
  locoid::check_experiments(experiments, "identify");
}

void check_source(const SampleSource& source) {
  if (source.experiments() == 0)
    fail("expected at least one experiment, got none (hint: a dataset needs /experiments/000)");
  if (source.outputs() < 1)
    fail("expected at least one output (p >= 1), got p = " + str(source.outputs()) +
         " (hint: y is p x N)");
}

void check_option_values(const IdentifyOptions& options) {
  if (options.block_rows < 0 || options.block_rows == 1)
    fail("expected block rows s >= 2 (or 0 = automatic), got " + str(options.block_rows) +
         " (hint: s = 2 is the smallest Hankel matrix with a past and a future)");
  if (options.order < 0) fail("expected order n >= 0 (0 = automatic), got " + str(options.order));
  if (options.order > 0 && options.block_rows > 0 && options.order >= options.block_rows)
    fail("order n = " + str(options.order) +
         " needs n < s, got block rows s = " + str(options.block_rows) + " (hint: use at least " +
         str(options.order + 1) + " block rows)");
  if (!(options.stability_margin >= 0 && options.stability_margin < 1))
    fail("expected a stability margin in [0, 1), got " + number_text(options.stability_margin) +
         " (hint: rho(A) <= 1 - margin)");
  if (options.threads < 1 || options.threads > 256)
    fail("expected threads in [1, 256], got " + std::to_string(options.threads) +
         " (hint: at most one per core pays off)");
  if (options.chunk_samples < 1)
    fail("expected chunk samples >= 1, got " + str(options.chunk_samples) + " (hint: the default " +
         str(kDefaultChunkSamples) + " suits most data)");
}

void check_options(const SampleSource& source, const IdentifyOptions& options) {
  check_option_values(options);
  if (source.inputs() == 0 && options.bd == BdMethod::kEq11)
    fail(
        "B/D method eq11 needs inputs, got m = 0 (hint: an output-only model has no B or D; use "
        "the default --bd ls)");
}

void check_dimensions(const SampleSource& source, Eigen::Index s, Eigen::Index order) {
  const Eigen::Index m = source.inputs(), p = source.outputs();
  if (s < 2) fail("expected block rows s >= 2, got " + str(s));
  if (order < 0) fail("expected order n >= 0 (0 = automatic), got " + str(order));
  if (order >= s)
    fail("order n = " + str(order) + " needs n < s, got block rows s = " + str(s) +
         " (hint: use at least " + str(order + 1) + " block rows)");
  Eigen::Index K = 0;
  for (std::size_t j = 0; j < source.experiments(); ++j) {
    const Eigen::Index N = source.samples(j);
    if (N < 2 * s)
      fail("experiment " + std::to_string(j) + ": expected at least 2s = " + str(2 * s) +
           " samples, got " + str(N) + " (hint: fewer block rows, or drop the short record)");
    K += hankel_columns(N, s);
  }
  const Eigen::Index rows = 2 * s * (m + p);
  if (K < rows)
    fail("expected at least 2s(m+p) = " + str(rows) + " Hankel columns in total, got K = " +
         str(K) + " (hint: more or longer experiments, or fewer block rows)");
}

}  // namespace locoid::detail
