// Rigid-body transfer of coefficients between reference points (see reference_point.hpp).
#include "drift_seakeeping/reference_point.hpp"

namespace drift_seakeeping::core {

Matrix6d rigidBodyMotionTransfer(const Eigen::Vector3d& r) {
  Eigen::Matrix3d cross;  // [r]x, so that [r]x v = r x v
  cross << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  Matrix6d h = Matrix6d::Identity();
  h.topRightCorner<3, 3>() = -cross;  // theta x r = -r x theta
  return h;
}

Matrix6d coefficientsAboutPoint(const Matrix6d& about_g, const Eigen::Vector3d& g_minus_p) {
  const Matrix6d h = rigidBodyMotionTransfer(g_minus_p);
  return h.transpose() * about_g * h;
}

}  // namespace drift_seakeeping::core
