// Rigid-body kinematics of the vessel.
#include "engine/rigid_body.hpp"

#include <algorithm>
#include <cmath>

#include "physics/hydro/reference_point.hpp"

namespace ctvsim::engine {

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return S;
}

Eigen::Matrix3d rotation_from_euler(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d euler_from_rotation(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

Matrix6d shift_matrix_O_to_G(const Matrix6d& M_O, const Eigen::Vector3d& p_OG_m) {
  const Matrix6d T = hydro::motion_transform_to_O(p_OG_m);
  return T.transpose() * M_O * T;
}

Vector6d shift_wrench_O_to_G(const Vector6d& wrench_O, const Eigen::Vector3d& p_OG_m) {
  Vector6d out = wrench_O;
  out.tail<3>() += (-p_OG_m).cross(Eigen::Vector3d(wrench_O.head<3>()));
  return out;
}

Vector6d displacement_O(const Eigen::Vector3d& p_WO_W_m, const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WO_hs_W_m) {
  Vector6d xi;
  xi.head<3>() = p_WO_W_m - p_WO_hs_W_m;
  xi.tail<3>() = euler_from_rotation(R_WB);
  return xi;
}

}  // namespace ctvsim::engine
