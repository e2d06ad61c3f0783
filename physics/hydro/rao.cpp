#include "physics/hydro/rao.hpp"

#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "physics/hydro/interpolation.hpp"
#include "physics/hydro/reference_point.hpp"

namespace ctvsim::hydro {

std::vector<Vector6cd> response_amplitude_operators(const BodyHydro& body, const RaoSystem& system, double beta_rad,
                                                    const ExcitationOptions& options) {
  if (body.excitation.empty()) throw std::invalid_argument(body.source + ": the database has no excitation (.3 or .2)");
  std::vector<int> dofs;
  for (int d = 0; d < kDofCount; ++d) {
    if (system.free[static_cast<std::size_t>(d)]) dofs.push_back(d);
  }
  if (dofs.empty()) throw std::invalid_argument("RAO: no free DOF");
  const auto nf = static_cast<Eigen::Index>(dofs.size());
  const Eigen::Matrix<std::complex<double>, 6, 6> t = motion_transform_to_O(system.lock_point_m).cast<std::complex<double>>();
  std::vector<Vector6cd> out;
  out.reserve(body.omega_rad_s.size());
  for (std::size_t k = 0; k < body.omega_rad_s.size(); ++k) {
    const double w = body.omega_rad_s[k];
    const Vector6cd f_O = excitation_coefficient(body, w, beta_rad, options);
    const Eigen::Matrix<std::complex<double>, 6, 6> z_O =
        (system.restoring - w * w * (system.mass + body.added_mass[k])).cast<std::complex<double>>() +
        std::complex<double>(0.0, w) * (body.damping[k] + system.extra_linear_damping).cast<std::complex<double>>();
    const Eigen::Matrix<std::complex<double>, 6, 6> z = t.transpose() * z_O * t;
    const Vector6cd f = t.transpose() * f_O;
    Eigen::MatrixXcd zr(nf, nf);
    Eigen::VectorXcd fr(nf);
    for (Eigen::Index a = 0; a < nf; ++a) {
      fr(a) = f(dofs[static_cast<std::size_t>(a)]);
      for (Eigen::Index b = 0; b < nf; ++b) zr(a, b) = z(dofs[static_cast<std::size_t>(a)], dofs[static_cast<std::size_t>(b)]);
    }
    const Eigen::FullPivLU<Eigen::MatrixXcd> lu(zr);
    if (!lu.isInvertible()) {
      throw std::runtime_error("RAO: singular system at " + std::to_string(w) + " rad/s (free DOF without restoring or inertia?)");
    }
    const Eigen::VectorXcd xr = lu.solve(fr);
    Vector6cd q = Vector6cd::Zero();
    for (Eigen::Index a = 0; a < nf; ++a) q(dofs[static_cast<std::size_t>(a)]) = xr(a);
    out.push_back(t * q);
  }
  return out;
}

}  // namespace ctvsim::hydro
