#pragma once
// Directional spreading D(theta) = c_s cos^{2s}(theta / 2) on [-pi, pi], theta relative to the mean
// direction, with the exact normalisation c_s = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)) so that
// D integrates to 1 (docs/design/PHYSICS.md section 2). Long-crested seas are the limit
// s -> infinity: one direction.

namespace ctvsim::waves {

class CosineSpreading {
 public:
  // Largest finite exponent accepted; beyond it the sea is, for all purposes here, long-crested.
  static constexpr double kMaxSpreadingS = 1000.0;

  // Spreading with exponent spreading_s in (0, kMaxSpreadingS].
  // @throws std::invalid_argument otherwise (use long-crested for s = infinity).
  explicit CosineSpreading(double spreading_s);

  // Density D(theta) in 1/rad at theta_rad relative to the mean direction (0 outside [-pi, pi]).
  double density_per_rad(double theta_rad) const;

  // Fraction of the spreading inside [-half_width_rad, half_width_rad], half_width in [0, pi].
  double fraction_within(double half_width_rad) const;

  // Half-width (rad) of the symmetric interval holding `fraction` of the spreading; fraction in (0, 1).
  // @throws std::invalid_argument if fraction is outside (0, 1).
  double half_width_for_fraction(double fraction) const;

  // Spreading exponent s (-).
  double spreading_s() const { return s_; }
  // Normalisation c_s (1/rad).
  double normalisation_per_rad() const { return c_s_; }

 private:
  double s_;
  double c_s_;
};

// c_s = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)) (1/rad), evaluated without overflow for s up to 1000.
// @throws std::invalid_argument if spreading_s is not in (0, CosineSpreading::kMaxSpreadingS].
double cosine_spreading_normalisation(double spreading_s);

}  // namespace ctvsim::waves
