// identify_dataset DATASET.h5: reads a locoid dataset file (docs/file_formats.md; `locoid synth lti
// ... -o d.h5` writes one), identifies a model from all its experiments with the default options,
// and prints the order, the leading singular values and the poles; when the file holds the true
// system, also the largest distance from a true pole to the nearest identified one.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <exception>
#include <iostream>
#include <limits>

#include "reference/ident/identify.hpp"
#include "reference/io/hdf5_files.hpp"

namespace {

Eigen::VectorXcd poles(const Eigen::MatrixXd& a) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(a).eigenvalues();
}

/// The largest distance from a pole of `truth` to the nearest pole of `model`.
double worst_pole_distance(const Eigen::VectorXcd& truth, const Eigen::VectorXcd& model) {
  double worst = 0;
  for (const std::complex<double>& t : truth) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const std::complex<double>& p : model) nearest = std::min(nearest, std::abs(t - p));
    worst = std::max(worst, nearest);
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: identify_dataset DATASET.h5\n";
    return 2;
  }
  try {
    const locoid::io::DatasetFile data = locoid::io::read_dataset(argv[1]);
    const locoid::IdentifyResult result = locoid::identify(data.experiments, {});
    if (result.status != locoid::IdentifyStatus::kSuccess) {
      std::cerr << "identify_dataset: " << argv[1] << ": " << result.message << '\n';
      return 1;
    }
    std::cout << "experiments " << data.experiments.size() << ", order " << result.order
              << ", block rows " << result.block_rows << '\n';
    std::cout << "singular values "
              << result.singular_values
                     .head(std::min<Eigen::Index>(result.singular_values.size(), result.order + 2))
                     .transpose()
              << '\n';
    const Eigen::VectorXcd identified = poles(result.model.A);
    std::cout << "poles " << identified.transpose() << '\n';
    if (data.truth)
      std::cout << "worst pole distance to the truth "
                << worst_pole_distance(poles(data.truth->A), identified) << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "identify_dataset: error: " << e.what() << '\n';
    return 1;
  }
}
