// Tests of physics/contact/coulomb_limit.cpp: the friction bound made consistent with the step's
// own normal force, against a solver whose normal force is affine in the bound (as a constraint
// solver's is while its set of active contacts holds) and against the closed-form fixed point.
#include "physics/contact/coulomb_limit.hpp"

#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>

namespace {

using ctvsim::contact::FrictionLimitSearch;
using ctvsim::contact::FrictionSolve;

// A step whose friction row would need DEMAND_N to hold and whose normal force is N0 + c |F|.
FrictionSolve affine_solve(double limit_N, double demand_N, double N0_N, double c) {
  const double friction_N = std::min(limit_N, demand_N);
  return FrictionSolve{limit_N, friction_N, N0_N + c * friction_N};
}

// Solves of the search until consistent; returns the accepted solve and counts the solves.
FrictionSolve search_until_consistent(double mu, double estimate_N, double demand_N, double N0_N, double c,
                                      int& solves) {
  FrictionLimitSearch search(mu, estimate_N);
  FrictionSolve solve;
  for (solves = 1; solves <= ctvsim::contact::kMaxFrictionSolves; ++solves) {
    solve = affine_solve(search.limit_N(), demand_N, N0_N, c);
    if (search.record(solve)) {
      break;
    }
  }
  return solve;
}

}  // namespace

TEST_CASE("a sliding step converges to F = mu N of its own normal force, whichever way friction pitches the bow") {
  // Reference: F = mu (N0 + c F) has the root F = mu N0 / (1 - mu c).
  const double mu = 0.6, N0_N = 1e5;
  for (const double c : {-0.65, -0.2, 0.0, 0.3, 0.65}) {
    CAPTURE(c);
    const double exact_N = mu * N0_N / (1.0 - mu * c);
    for (const double estimate_N : {0.0, 0.5 * N0_N, N0_N, 2.0 * N0_N}) {
      CAPTURE(estimate_N);
      int solves = 0;
      const FrictionSolve solve = search_until_consistent(mu, estimate_N, 1e9, N0_N, c, solves);
      CHECK(solves <= 4);
      CHECK(std::abs(solve.friction_N / exact_N - 1.0) < ctvsim::contact::kFrictionLimitTolerance);
      CHECK(std::abs(solve.friction_N / (mu * solve.normal_N) - 1.0) <= ctvsim::contact::kFrictionLimitTolerance);
    }
  }
}

TEST_CASE("a held step is accepted when its friction is within mu N, and re-solved when the bound let it exceed that") {
  const double mu = 0.8, N0_N = 1e5;
  int solves = 0;
  // Holding needs 50 kN, the static limit is 80 kN: held at once.
  FrictionSolve solve = search_until_consistent(mu, N0_N, 5e4, N0_N, 0.0, solves);
  CHECK(solves == 1);
  CHECK(solve.friction_N == 5e4);
  // Holding needs 90 kN but the estimate allowed 96 kN: above mu N = 80 kN, so the step is
  // solved again and breaks away at exactly mu N.
  solve = search_until_consistent(mu, 1.2 * N0_N, 9e4, N0_N, 0.0, solves);
  CHECK(solves == 2);
  CHECK(ctvsim::contact::at_bound(solve));
  CHECK(solve.friction_N == doctest::Approx(8e4).epsilon(1e-12));
  // No normal force: no friction either.
  solve = search_until_consistent(mu, N0_N, 5e4, 0.0, 0.0, solves);
  CHECK(solve.friction_N == 0.0);
}

TEST_CASE("at_bound and consistent follow their definitions") {
  using ctvsim::contact::at_bound;
  using ctvsim::contact::consistent;
  CHECK(at_bound({100.0, 100.0, 200.0}));
  CHECK_FALSE(at_bound({100.0, 99.0, 200.0}));
  CHECK(at_bound({0.0, 0.0, 200.0}));
  CHECK_FALSE(consistent({0.0, 0.0, 200.0}, 0.5));
  CHECK(consistent({0.0, 0.0, 200.0}, 0.0));
  CHECK(consistent({100.0, 100.0, 200.0}, 0.5));
  CHECK_FALSE(consistent({100.0, 100.0, 190.0}, 0.5));
  CHECK(consistent({100.0, 60.0, 200.0}, 0.5));
  CHECK_FALSE(consistent({200.0, 150.0, 200.0}, 0.5));
  CHECK_THROWS_AS(FrictionLimitSearch(-0.1, 1.0), std::invalid_argument);
}
