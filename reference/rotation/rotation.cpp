#include "reference/rotation/rotation.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

namespace locoid {

Eigen::Matrix3d to_matrix(const Eigen::Quaterniond& q) { return q.normalized().toRotationMatrix(); }

bool is_rotation(const Eigen::Matrix3d& R, double tol) {
  if (!R.allFinite()) return false;
  return (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tol &&
         std::abs(R.determinant() - 1.0) <= tol;
}

namespace {
void require_rotation(const Eigen::Matrix3d& R, const char* who) {
  if (!is_rotation(R)) {
    std::ostringstream os;
    os << who << ": expected a rotation matrix (R R^T = I, det R = 1 within 1e-6), got\n"
       << R << "\n(hint: orthonormalise it first, e.g. with a polar decomposition)";
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

Eigen::Quaterniond to_quaternion(const Eigen::Matrix3d& R) {
  require_rotation(R, "to_quaternion");
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

double geodesic_angle(const Eigen::Matrix3d& a_R, const Eigen::Matrix3d& b_R) {
  require_rotation(a_R, "geodesic_angle");
  require_rotation(b_R, "geodesic_angle");
  return geodesic_angle(Eigen::Quaterniond(a_R), Eigen::Quaterniond(b_R));
}

}  // namespace locoid
