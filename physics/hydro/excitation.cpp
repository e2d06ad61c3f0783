#include "physics/hydro/excitation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/hydro/interpolation.hpp"
#include "physics/waves/dispersion.hpp"
#include "physics/waves/elevation_phase.hpp"

namespace ctvsim::hydro {

namespace {

// The incident elevation at BODY's reference point per unit elevation at the database origin, at
// OMEGA_RAD_S and BETA_RAD: 1 when the point is the origin (or the database gives no geometry).
std::complex<double> reference_point_phase(const BodyHydro& body, double omega_rad_s, double beta_rad) {
  if (!body.geometry) return 1.0;
  const Eigen::Vector3d& p_m = body.geometry->position_m;
  if (p_m.x() == 0.0 && p_m.y() == 0.0) return 1.0;
  if (std::isnan(body.depth_m)) {
    throw std::invalid_argument(body.source + ": the database gives the body's position but no water depth (.out): "
                                "the wavenumber that refers the excitation to the body is unknown");
  }
  const double k_rad_m = waves::wavenumber_rad_m(omega_rad_s, waves::Water{body.depth_m, body.g_m_s2});
  return waves::elevation_phase(k_rad_m, beta_rad, p_m.x(), p_m.y());
}

// X of database entry (IW, IB) referred to the incident elevation at BODY's reference point.
Vector6cd referred_to_body(const BodyHydro& body, int iw, int ib) {
  const auto& x = body.excitation[static_cast<std::size_t>(iw)];
  return x.col(ib) *
         std::conj(reference_point_phase(body, body.omega_rad_s[static_cast<std::size_t>(iw)],
                                         body.beta_rad[static_cast<std::size_t>(ib)]));
}

}  // namespace

Vector6cd excitation_coefficient(const BodyHydro& body, double omega_rad_s, double beta_rad,
                                 const ExcitationOptions& options) {
  if (body.excitation.empty()) throw std::invalid_argument(body.source + ": the database has no excitation (.3 or .2)");
  const CubicStencil f = cubic_frequency_stencil(body.omega_rad_s, omega_rad_s);
  const CubicStencil h = cubic_heading_stencil(body.beta_rad, beta_rad, options.port_starboard_symmetric);
  Vector6cd x = Vector6cd::Zero();
  for (std::size_t q = 0; q < static_cast<std::size_t>(h.n); ++q) {
    Vector6cd at_heading = Vector6cd::Zero();
    for (std::size_t p = 0; p < static_cast<std::size_t>(f.n); ++p) {
      at_heading += f.w[p] * referred_to_body(body, f.i[p], h.i[q]);
    }
    if (h.mirrored[q]) {
      for (int d = 0; d < kDofCount; ++d) at_heading(d) *= mirror_sign(d);
    }
    x += h.w[q] * at_heading;
  }
  if (h.mirrored_heading) {
    for (int d = 0; d < kDofCount; ++d) x(d) *= mirror_sign(d);
  }
  return x * reference_point_phase(body, omega_rad_s, beta_rad);
}

Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> excitation_coefficients(
    const BodyHydro& body, std::span<const double> omega_rad_s, std::span<const double> beta_rad,
    const ExcitationOptions& options) {
  const auto nb = static_cast<Eigen::Index>(beta_rad.size());
  Eigen::Matrix<std::complex<double>, 6, Eigen::Dynamic> out(6, static_cast<Eigen::Index>(omega_rad_s.size()) * nb);
  for (std::size_t iw = 0; iw < omega_rad_s.size(); ++iw) {
    for (std::size_t ib = 0; ib < beta_rad.size(); ++ib) {
      out.col(static_cast<Eigen::Index>(iw) * nb + static_cast<Eigen::Index>(ib)) =
          excitation_coefficient(body, omega_rad_s[iw], beta_rad[ib], options);
    }
  }
  return out;
}

}  // namespace ctvsim::hydro
