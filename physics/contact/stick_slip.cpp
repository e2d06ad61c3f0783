// Static and dynamic Coulomb friction of the fender as a whole.
#include "physics/contact/stick_slip.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ctvsim::contact {

void validate(const FrictionLaw& law) {
  if (!(law.mu_static >= 0.0) || !std::isfinite(law.mu_static)) {
    throw std::invalid_argument("friction: mu_static = " + std::to_string(law.mu_static) +
                                "; allowed: a finite value >= 0");
  }
  if (!(law.mu_dynamic >= 0.0) || law.mu_dynamic > law.mu_static) {
    throw std::invalid_argument("friction: mu_dynamic = " + std::to_string(law.mu_dynamic) +
                                "; allowed: 0 <= mu_dynamic <= mu_static (" +
                                std::to_string(law.mu_static) + ")");
  }
  if (!(law.stick_speed_m_s > 0.0) || !std::isfinite(law.stick_speed_m_s)) {
    throw std::invalid_argument("friction: stick_speed_m_s = " + std::to_string(law.stick_speed_m_s) +
                                "; allowed: a finite value > 0");
  }
}

double friction_coefficient(ContactPhase phase, const FrictionLaw& law) {
  switch (phase) {
    case ContactPhase::stick: return law.mu_static;
    case ContactPhase::slip: return law.mu_dynamic;
    case ContactPhase::separated: break;
  }
  return 0.0;
}

ContactPhase phase_at_first_touch(double sliding_speed_m_s, const FrictionLaw& law) {
  return sliding_speed_m_s < law.stick_speed_m_s ? ContactPhase::stick : ContactPhase::slip;
}

ContactPhase phase_after_step(bool touching, bool friction_at_bound) {
  if (!touching) {
    return ContactPhase::separated;
  }
  return friction_at_bound ? ContactPhase::slip : ContactPhase::stick;
}

}  // namespace ctvsim::contact
