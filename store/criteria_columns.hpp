// The runs table's criteria columns: one per RunCriteria field, same name, in struct order.
#pragma once

#include <array>

#include "engine/run_result.hpp"

namespace ctvsim::store {

// One criteria column: its name and the RunCriteria member it holds (a double or an int).
struct CriteriaColumn {
  const char* name;
  double engine::RunCriteria::*real = nullptr;   // set for REAL columns
  int engine::RunCriteria::*count = nullptr;     // set for INTEGER columns
  bool unmeasured_allowed = false;               // NULL in an ok run means "not measured" (a column a
                                                 // schema migration added: the older runs keep NULL)
};

// Every RunCriteria field, in declaration order (the runs table's column order; the columns added by
// a later schema version sit in the same order, at the end of the runs table of a migrated database).
inline constexpr std::array<CriteriaColumn, 22> kCriteriaColumns{{
    {"friction", &engine::RunCriteria::friction, nullptr},
    {"friction_carbon_trust", &engine::RunCriteria::friction_carbon_trust, nullptr},
    {"roll_rms_deg", &engine::RunCriteria::roll_rms_deg, nullptr},
    {"lateral", &engine::RunCriteria::lateral, nullptr},
    {"waves", nullptr, &engine::RunCriteria::waves},
    {"slip_events", nullptr, &engine::RunCriteria::slip_events},
    {"slips_over_threshold", nullptr, &engine::RunCriteria::slips_over_threshold},
    {"total_slid_m", &engine::RunCriteria::total_slid_m, nullptr},
    {"max_slip_m", &engine::RunCriteria::max_slip_m, nullptr},
    {"max_excursion_m", &engine::RunCriteria::max_excursion_m, nullptr},
    {"stick_fraction", &engine::RunCriteria::stick_fraction, nullptr},
    {"contact_losses", nullptr, &engine::RunCriteria::contact_losses},
    {"mean_normal_N", &engine::RunCriteria::mean_normal_N, nullptr},
    {"max_normal_N", &engine::RunCriteria::max_normal_N, nullptr},
    {"heave_rms_m", &engine::RunCriteria::heave_rms_m, nullptr},
    {"pitch_rms_deg", &engine::RunCriteria::pitch_rms_deg, nullptr},
    {"sway_reaction_rms_N", &engine::RunCriteria::sway_reaction_rms_N, nullptr},
    {"yaw_reaction_rms_N_m", &engine::RunCriteria::yaw_reaction_rms_N_m, nullptr},
    {"energy_cut_frequency", &engine::RunCriteria::energy_cut_frequency, nullptr},
    {"energy_cut_direction", &engine::RunCriteria::energy_cut_direction, nullptr},
    {"coulomb_slide_breach", &engine::RunCriteria::coulomb_slide_breach, nullptr, true},
    {"coulomb_stick_breach", &engine::RunCriteria::coulomb_stick_breach, nullptr, true},
}};

}  // namespace ctvsim::store
