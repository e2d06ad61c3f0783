// Rigid-body kinematics of the vessel: the generalised displacement of the reference point O (the
// database origin) and 6 x 6 matrices and wrenches moved from O to the centre of gravity G.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ctvsim::engine {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Skew matrix S(r) with S(r) v = r x v.
Eigen::Matrix3d skew(const Eigen::Vector3d& r);

// Rotation R_WB = Rz(yaw) Ry(pitch) Rx(roll) (Tait-Bryan z-y-x, seakeeping convention), rad.
Eigen::Matrix3d rotation_from_euler(double roll_rad, double pitch_rad, double yaw_rad);

// (roll, pitch, yaw) of R_WB in the same convention, rad (pitch in [-pi/2, pi/2]).
Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R_WB);

// A 6 x 6 matrix about O re-expressed about G (same axes): T^T M_O T, T = hydro::motion_transform_to_O(p_OG).
Matrix6d shift_matrix_O_to_G(const Matrix6d& M_O, const Eigen::Vector3d& p_OG_m);

// A wrench (force, moment about O) re-expressed as (force, moment about G): M_G = M_O + p_GO x F.
Vector6d shift_wrench_O_to_G(const Vector6d& wrench_O, const Eigen::Vector3d& p_OG_m);

// Generalised displacement of O from its hydrostatic pose: (p_WO - p_WO_hs, roll, pitch, yaw), m and rad.
Vector6d displacement_O(const Eigen::Vector3d& p_WO_W_m, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WO_hs_W_m);

}  // namespace ctvsim::engine
