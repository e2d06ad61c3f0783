// Human-readable labels and numbers.
#include "tools/report/labels.hpp"

#include <cmath>

#include <fmt/format.h>

namespace ctvsim::report {

std::string sea_state_name(int sea_state_index) { return fmt::format("Sea state {}", sea_state_index); }

std::string sea_state_label(const engine::SeaStateSpec& sea_state) {
  if (sea_state.regular) {
    return fmt::format("H {:g} m, T {:g} s, regular", sea_state.height_m, sea_state.period_s);
  }
  return fmt::format("Hs {:g} m, Tp {:g} s", sea_state.hs_m, sea_state.tp_s);
}

std::string spectrum_label(const engine::SeaStateSpec& sea_state) {
  if (sea_state.regular) {
    return "regular";
  }
  return std::isfinite(sea_state.spreading_s)
             ? fmt::format("gamma {:g}, spreading s = {:g}", sea_state.gamma, sea_state.spreading_s)
             : fmt::format("gamma {:g}, long-crested", sea_state.gamma);
}

std::string display_number(double value, DisplayUnit unit) {
  if (!std::isfinite(value)) {
    return "-";
  }
  const double shown = value * display_factor(unit);
  switch (unit) {
    case DisplayUnit::percent: return fmt::format("{:.2f}", shown);
    case DisplayUnit::degrees: return fmt::format("{:.3f}", shown);
    default: return fmt::format("{:.4g}", shown);
  }
}

std::string quantity_label(const Quantity& quantity) {
  const std::string unit = display_unit_text(quantity.unit);
  return unit.empty() ? std::string(quantity.label) : fmt::format("{} [{}]", quantity.label, unit);
}

}  // namespace ctvsim::report
