// Static and dynamic Coulomb friction of the fender as a whole (docs/design/PHYSICS.md section 4):
// its phase, the coefficient each phase uses, and how the phase follows from what a time step did.
#pragma once

namespace ctvsim::contact {

// Phase of the fender on the landing; the values are the codes of TimeSeries::contact_state.
enum class ContactPhase : int { separated = 0, stick = 1, slip = 2 };

// Coulomb friction with distinct static and dynamic coefficients.
struct FrictionLaw {
  double mu_static = 0.8;            // -, friction limit while stuck
  double mu_dynamic = 0.6;           // -, friction while sliding
  double stick_speed_m_s = 0.01;     // m/s, a fender that first touches slower than this starts stuck
};

// Throws std::invalid_argument unless 0 <= mu_dynamic <= mu_static and stick_speed_m_s > 0.
void validate(const FrictionLaw& law);

// Friction coefficient of a step in PHASE (mu_s stuck, mu_d sliding, 0 apart).
double friction_coefficient(ContactPhase phase, const FrictionLaw& law);

// Phase a contact starts in when it appears, from its sliding speed at first touch.
ContactPhase phase_at_first_touch(double sliding_speed_m_s, const FrictionLaw& law);

// Phase for the next step from the step just solved: separated without normal force; slip when the
// friction was at its bound mu N (stuck: the static limit was reached, the fender breaks away;
// sliding: it goes on sliding); stick when the friction held the fender below its bound.
ContactPhase phase_after_step(bool touching, bool friction_at_bound);

}  // namespace ctvsim::contact
