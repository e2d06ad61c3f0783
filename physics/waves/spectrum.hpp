#pragma once
// JONSWAP wave spectrum S(omega) for (Hs, Tp, gamma); Pierson-Moskowitz is gamma = 1
// (docs/design/PHYSICS.md section 2).
//
// S(w) = A_gamma (5/16) Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4) gamma^r(w),
// r(w) = exp(-(w - wp)^2 / (2 sigma^2 wp^2)), sigma = 0.07 for w <= wp and 0.09 above, wp = 2 pi / Tp.
// A_gamma is not the usual empirical fit (1 - 0.287 ln gamma, DNV-RP-C205 3.5.5.4) but the exact
// constant, computed by quadrature, that makes the continuous m0 equal Hs^2/16. Quadratures use the
// variable x = exp(-5/4 (wp/w)^4), the Pierson-Moskowitz cumulative energy fraction, in which the
// integrand A_gamma gamma^r is bounded and smooth on [0, 1].

namespace ctvsim::waves {

class JonswapSpectrum {
 public:
  // Spectrum of significant height hs_m (m), peak period tp_s (s), peak enhancement gamma (>= 1).
  // @throws std::invalid_argument if hs_m <= 0, tp_s <= 0, gamma < 1 or gamma > 20, or any is not finite.
  JonswapSpectrum(double hs_m, double tp_s, double gamma);

  // Spectral density S(omega) in m^2 s / rad at omega_rad_s (0 for omega <= 0).
  double density_m2_s(double omega_rad_s) const;

  // Fraction of m0 = Hs^2/16 carried by frequencies below omega_rad_s, in [0, 1].
  double energy_fraction_below(double omega_rad_s) const;

  // Fraction of m0 carried by frequencies above omega_rad_s, in [0, 1] (computed directly, not as 1 - below).
  double energy_fraction_above(double omega_rad_s) const;

  // Frequency (rad/s) below which the fraction `fraction` of m0 lies; fraction in (0, 1).
  // @throws std::invalid_argument if fraction is outside (0, 1).
  double omega_at_energy_fraction(double fraction) const;

  // Significant wave height Hs (m).
  double hs_m() const { return hs_m_; }
  // Peak period Tp (s).
  double tp_s() const { return tp_s_; }
  // Peak enhancement factor gamma (-).
  double gamma() const { return gamma_; }
  // Peak frequency wp = 2 pi / Tp (rad/s).
  double omega_peak_rad_s() const { return omega_peak_rad_s_; }
  // Zeroth moment Hs^2/16 (m^2).
  double m0_m2() const { return hs_m_ * hs_m_ / 16.0; }
  // Normalisation A_gamma (dimensionless, 1 for gamma = 1).
  double normalisation() const { return normalisation_; }

 private:
  // gamma^r(w(x)) at the Pierson-Moskowitz energy fraction x in [0, 1].
  double peak_enhancement_at_fraction(double x) const;
  // Integral of A_gamma gamma^r over PM fraction [0, x].
  double energy_fraction_below_pm_fraction(double x) const;
  // Integral of A_gamma gamma^r over PM fraction [x, 1].
  double energy_fraction_above_pm_fraction(double x) const;

  double hs_m_;
  double tp_s_;
  double gamma_;
  double omega_peak_rad_s_;
  double normalisation_ = 1.0;
};

}  // namespace ctvsim::waves
