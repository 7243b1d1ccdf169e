// Moving 6x6 coefficient matrices between reference points (rigid-body kinematics).
// The package states everything about the centre of gravity G; these give the same quantities
// about any other point P (e.g. VERES's Lpp/2 on the waterline, test_motions_s175_veres).
//
// With r = G - P (body axes), the motion of G is xi_G = H xi_P, H = [[I, -[r]x], [0, I]], and by
// virtual work the generalised force about P is f_P = H^T f_G. Hence M_P = H^T M_G H for mass,
// added mass, damping and (first order) the radiation parts.
#pragma once

#include <Eigen/Core>

#include "drift_seakeeping/types.hpp"

namespace drift_seakeeping::core {

/// H = [[I, -[r]x], [0, I]] for r = G - P [m].
Matrix6d rigidBodyMotionTransfer(const Eigen::Vector3d& g_minus_p);

/// A 6x6 coefficient matrix about G expressed about P: H^T M H.
Matrix6d coefficientsAboutPoint(const Matrix6d& about_g, const Eigen::Vector3d& g_minus_p);

}  // namespace drift_seakeeping::core
