// The friction bound of one time step made consistent with that step's normal force. A constraint
// solver such as ODE's bounds a friction row by a fixed force L; Coulomb needs L = mu N with N the
// normal force of the same solve, which depends on L (the friction at the bow pitches the vessel
// into or off the landing). The step is solved again with a corrected bound until it is consistent.
#pragma once

#include <optional>

namespace ctvsim::contact {

// What one solve of the step returned for a friction row bounded by limit_N.
struct FrictionSolve {
  double limit_N = 0.0;                                          // the bound the friction row had (>= 0)
  double friction_N = 0.0;                                       // magnitude of the tangential force applied
  double normal_N = 0.0;                                         // total normal force of the same solve (>= 0)
};

// |L - mu N| accepted as consistent, relative to mu N (the Coulomb breach it allows).
inline constexpr double kFrictionLimitTolerance = 2e-4;
// A friction force this close to its bound (relative) is at the bound: the row slid.
inline constexpr double kFrictionBoundTolerance = 1e-9;
// Solves of one search at most (a step makes one, or two or three when it breaks away across the
// tube or comes to rest); the last is kept whatever its residual (the run's diagnostics show it).
inline constexpr int kMaxFrictionSolves = 8;

// True when the friction row was at its bound (it could not hold the contact, so it slid); a zero
// bound is always reached (no friction holds nothing).
bool at_bound(const FrictionSolve& solve);

// True when SOLVE obeys Coulomb with coefficient MU: held with |F| <= mu N, or at a bound that is
// mu N within kFrictionLimitTolerance (forces below 1e-9 N count as zero).
bool consistent(const FrictionSolve& solve, double mu);

// The search for the consistent bound of one step, for a coefficient mu (mu_s stuck, mu_d sliding).
class FrictionLimitSearch {
 public:
  // MU >= 0; NORMAL_ESTIMATE_N: the normal force expected this step (the first bound is mu times it).
  FrictionLimitSearch(double mu, double normal_estimate_N);

  // The bound for the next solve.
  [[nodiscard]] double limit_N() const { return limit_N_; }
  // Records the solve made with limit_N(); returns true when it is consistent, otherwise sets the
  // next bound: the secant root of L - mu N(L) through the last two solves at their bound (N is
  // affine in L while the set of active contacts holds), else mu N of this solve.
  bool record(const FrictionSolve& solve);

 private:
  double mu_ = 0.0;                                              // Coulomb coefficient of this step
  double limit_N_ = 0.0;                                         // bound of the next solve
  std::optional<FrictionSolve> last_at_bound_;                   // the previous solve at its bound
};

}  // namespace ctvsim::contact
