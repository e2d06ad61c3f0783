#include "physics/hydro/radiation_fit.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace ctvsim::hydro {
namespace {

// Trapezoid weights of the ascending frequencies OMEGA (half intervals at the ends).
std::vector<double> trapezoid_weights(const std::vector<double>& omega) {
  std::vector<double> w(omega.size(), 0.0);
  if (omega.size() == 1) {
    w[0] = 1.0;
    return w;
  }
  for (std::size_t f = 0; f + 1 < omega.size(); ++f) {
    const double half = 0.5 * (omega[f + 1] - omega[f]);
    w[f] += half;
    w[f + 1] += half;
  }
  return w;
}

// Pair scales sqrt(max|X_ii| max|X_jj|) of the matrices X at the frequencies F.
Eigen::MatrixXd pair_scales(const std::vector<Eigen::MatrixXd>& x, const std::vector<std::size_t>& f) {
  const Eigen::Index n = x[f.front()].rows();
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(n);
  for (std::size_t i : f) peak = peak.cwiseMax(x[i].diagonal().cwiseAbs());
  return (peak * peak.transpose()).cwiseSqrt();
}

}  // namespace

RadiationTransfer retardation_transfer(const RetardationFunctions& k) {
  return [&k](double omega_rad_s) -> Eigen::MatrixXcd {
    const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(k.n_modes, k.n_modes);
    // added_mass_from_retardation with A_inf = 0 is -(1/w) int K sin, so Im H = w times it.
    return damping_from_retardation(k, omega_rad_s).cast<std::complex<double>>() +
           std::complex<double>(0.0, omega_rad_s) * added_mass_from_retardation(k, zero, omega_rad_s);
  };
}

AddedMassInfFit fit_added_mass_inf(const RadiationData& data, const RadiationTransfer& h, double memory_s) {
  std::vector<double> omega;
  std::vector<std::size_t> index;
  for (std::size_t f = 0; f < data.omega_rad_s.size(); ++f) {
    if (data.omega_rad_s[f] * memory_s >= 2.0 * std::numbers::pi) {
      omega.push_back(data.omega_rad_s[f]);
      index.push_back(f);
    }
  }
  if (omega.empty()) {
    throw std::invalid_argument("A_inf fit: no database frequency has w T >= 2 pi for memory T = " +
                                std::to_string(memory_s) + " s");
  }
  const std::vector<double> weight = trapezoid_weights(omega);
  const auto n = static_cast<Eigen::Index>(data.n_modes());
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd lo = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  Eigen::MatrixXd hi = -lo;
  double total = 0.0;
  for (std::size_t m = 0; m < omega.size(); ++m) {
    // Ogilvie's pointwise estimate A(w) - Im H(w) / w.
    const Eigen::MatrixXd estimate = data.added_mass[index[m]] - h(omega[m]).imag() / omega[m];
    sum += weight[m] * estimate;
    total += weight[m];
    lo = lo.cwiseMin(estimate);
    hi = hi.cwiseMax(estimate);
  }
  AddedMassInfFit fit;
  fit.added_mass_inf = sum / total;
  fit.spread = hi - lo;
  if (data.added_mass_inf) fit.file_minus_fit = *data.added_mass_inf - fit.added_mass_inf;
  fit.lo_rad_s = omega.front();
  fit.hi_rad_s = omega.back();
  fit.n_frequencies = static_cast<int>(omega.size());
  return fit;
}

RadiationMismatch radiation_mismatch(const RadiationData& data, const RadiationTransfer& h, const Eigen::MatrixXd& a_inf,
                                     double lo_rad_s, double hi_rad_s, const Eigen::MatrixXd& frame) {
  // The database frequencies in the band and the two that enclose it.
  const std::vector<double>& om = data.omega_rad_s;
  if (om.empty() || !(lo_rad_s <= hi_rad_s) || hi_rad_s < om.front() || lo_rad_s > om.back()) {
    throw std::invalid_argument("radiation mismatch: the band " + std::to_string(lo_rad_s) + " .. " +
                                std::to_string(hi_rad_s) + " rad/s is outside the database's frequencies");
  }
  std::size_t first = 0, last = om.size() - 1;
  while (first + 1 < om.size() && om[first + 1] <= lo_rad_s) ++first;
  while (last > 0 && om[last - 1] >= hi_rad_s) --last;
  std::vector<std::size_t> band, all;
  for (std::size_t f = first; f <= last; ++f) band.push_back(f);
  for (std::size_t f = 0; f < om.size(); ++f) all.push_back(f);
  const auto n = static_cast<Eigen::Index>(data.n_modes());
  const Eigen::MatrixXd t = frame.size() == 0 ? Eigen::MatrixXd::Identity(n, n) : frame;
  const auto in_frame = [&t](const Eigen::MatrixXd& x) -> Eigen::MatrixXd { return t.transpose() * x * t; };
  std::vector<Eigen::MatrixXd> a(om.size()), b(om.size());
  for (std::size_t f : all) {
    a[f] = in_frame(data.added_mass[f]);
    b[f] = in_frame(data.damping[f]);
  }
  const Eigen::MatrixXd a_scale = pair_scales(a, all);
  const Eigen::MatrixXd b_scale = pair_scales(b, all);
  RadiationMismatch out;
  out.lo_rad_s = lo_rad_s;
  out.hi_rad_s = hi_rad_s;
  out.n_frequencies = static_cast<int>(band.size());
  out.added_mass = out.damping = out.added_mass_at_rad_s = out.damping_at_rad_s = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t f : band) {
    const double w = om[f];
    const Eigen::MatrixXcd hw = h(w);
    const Eigen::MatrixXd a_error = (in_frame(a_inf + hw.imag() / w) - a[f]).cwiseAbs();
    const Eigen::MatrixXd b_error = (in_frame(hw.real()) - b[f]).cwiseAbs();
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) {
        const double ea = a_scale(i, j) > 0.0 ? a_error(i, j) / a_scale(i, j) : 0.0;
        const double eb = b_scale(i, j) > 0.0 ? b_error(i, j) / b_scale(i, j) : 0.0;
        if (ea > out.added_mass(i, j)) {
          out.added_mass(i, j) = ea;
          out.added_mass_at_rad_s(i, j) = w;
        }
        if (eb > out.damping(i, j)) {
          out.damping(i, j) = eb;
          out.damping_at_rad_s(i, j) = w;
        }
      }
    }
  }
  return out;
}

}  // namespace ctvsim::hydro
