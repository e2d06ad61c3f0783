// Human-readable labels and numbers shared by the text formats, the plots and the HTML page.
#pragma once

#include <string>

#include "engine/case_spec.hpp"
#include "tools/report/criteria_catalogue.hpp"

namespace ctvsim::report {

// "Sea state 3": a sea state named by its 0-based index in the campaign, as --sea-state and
// --series-sea-state take it and the JSON and CSV reports write it.
std::string sea_state_name(int sea_state_index);

// "Hs 1.75 m, Tp 11.3 s" (irregular) or "H 1.5 m, T 8 s, regular".
std::string sea_state_label(const engine::SeaStateSpec& sea_state);

// The spectrum's shape: "gamma 3.3, spreading s = 10", "gamma 3.3, long-crested" or "regular".
std::string spectrum_label(const engine::SeaStateSpec& sea_state);

// VALUE (stored units) in display units without the unit text: percent with 2 decimals,
// degrees with 3, other quantities with 4 significant digits; "-" when not finite.
std::string display_number(double value, DisplayUnit unit);

// A quantity's label with its display unit in brackets, e.g. "Friction Gamma_f [%]".
std::string quantity_label(const Quantity& quantity);

}  // namespace ctvsim::report
