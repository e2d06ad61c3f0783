#include "physics/hydro/reference_point.hpp"

namespace ctvsim::hydro {

Matrix6d motion_transform_to_O(const Eigen::Vector3d& p_OP_m) {
  Matrix6d t = Matrix6d::Identity();
  // S(p_OP): the cross-product matrix, p_OP x theta.
  t(0, 4) = -p_OP_m.z();
  t(0, 5) = p_OP_m.y();
  t(1, 3) = p_OP_m.z();
  t(1, 5) = -p_OP_m.x();
  t(2, 3) = -p_OP_m.y();
  t(2, 4) = p_OP_m.x();
  return t;
}

}  // namespace ctvsim::hydro
