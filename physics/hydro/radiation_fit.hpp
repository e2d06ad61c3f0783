// The radiation model the engine uses, held to its database.
//
// The time-domain radiation force is mu(t) = A_inf a(t) + int_0^t K(t - s) v(s) ds, with K built
// from the database's B(w) (retardation.hpp) and realised as sampled K or a fitted state-space
// model. Its transfer function H(w) = int_0^inf K(t) exp(-i w t) dt gives, by Ogilvie (1964),
//   B_rec(w) = Re H(w),   A_rec(w) = A_inf + Im H(w) / w.
// K knows B only where it is given (and on the stated tail above the last frequency), so the
// file's infinite-frequency A_inf (the exact limit of the full, unknown B) does not, in general,
// make A_rec equal the database's A(w): the B left out above the last frequency shifts A_rec by
// nearly a constant (2/pi) int B(v) / v^2 dv in the band, which a fitted A_inf takes up exactly.
//
// The fit: A_inf minimising sum_f w_f |A_rec(w_f) - A(w_f)|^2 over the database frequencies with
// w_f T >= 2 pi (the sine transform of a K tapered at T means nothing below), w_f the trapezoid
// weights of the frequency grid (a least-squares fit of the continuous band). Pair by pair, the
// minimiser is the weighted mean of Ogilvie's pointwise estimate A(w_f) - Im H(w_f) / w_f.
//
// The check: over a band [lo, hi] (the frequencies a sea state uses), the largest
// |A_rec - A| and |B_rec - B| at the database frequencies in the band and the two enclosing it,
// each relative to its pair's scale sqrt(max|X_ii| max|X_jj|) (max over all the database's
// frequencies, so that a narrow band is judged against the mode's size; X = A or B), optionally
// in another frame:
// X' = T^T X T for a velocity transform v = T v' (e.g. modes about G instead of the database's O).
#pragma once

#include <functional>
#include <optional>

#include <Eigen/Core>

#include "physics/hydro/radiation_data.hpp"
#include "physics/hydro/retardation.hpp"

namespace ctvsim::hydro {

// H(w) of a radiation model, (N x N): B_rec(w) + i w (A_rec(w) - A_inf).
using RadiationTransfer = std::function<Eigen::MatrixXcd(double omega_rad_s)>;

// H(w) of the sampled retardation functions K: int_0^T K(t) exp(-i w t) dt (K must outlive it).
RadiationTransfer retardation_transfer(const RetardationFunctions& k);

// The least-squares A_inf of a radiation model.
struct AddedMassInfFit {
  Eigen::MatrixXd added_mass_inf;                 // (N x N) fitted A_inf: kg, kg m, kg m^2
  Eigen::MatrixXd spread;                         // (N x N) max - min of Ogilvie's pointwise estimate, same units
  std::optional<Eigen::MatrixXd> file_minus_fit;  // (N x N) the database's A_inf less the fitted one (when given)
  double lo_rad_s = 0.0;                          // lowest frequency fitted
  double hi_rad_s = 0.0;                          // highest frequency fitted
  int n_frequencies = 0;                          // database frequencies fitted
};

// A_inf fitted by least squares so that the model H of memory MEMORY_S reproduces DATA's A(w).
// @throws std::invalid_argument when no database frequency satisfies w T >= 2 pi.
AddedMassInfFit fit_added_mass_inf(const RadiationData& data, const RadiationTransfer& h, double memory_s);

// How far the reconstructed A(w), B(w) are from the database over a band.
struct RadiationMismatch {
  double lo_rad_s = 0.0;                  // band checked
  double hi_rad_s = 0.0;
  int n_frequencies = 0;                  // database frequencies checked
  Eigen::MatrixXd added_mass;             // (N x N) max |A_rec - A| / scale (0 where the scale is 0)
  Eigen::MatrixXd damping;                // (N x N) max |B_rec - B| / scale
  Eigen::MatrixXd added_mass_at_rad_s;    // (N x N) frequency of that maximum
  Eigen::MatrixXd damping_at_rad_s;       // (N x N) frequency of that maximum
};

// The mismatch of the model H with A_INF against DATA at its frequencies in [LO_RAD_S, HI_RAD_S]
// (and the two enclosing it), in the frame of the velocity transform FRAME (N x N; empty: the
// database's own).
// @throws std::invalid_argument when the band lies outside the database's frequencies.
RadiationMismatch radiation_mismatch(const RadiationData& data, const RadiationTransfer& h, const Eigen::MatrixXd& a_inf,
                                     double lo_rad_s, double hi_rad_s, const Eigen::MatrixXd& frame = {});

}  // namespace ctvsim::hydro
