// Slip events of the fender on the landing.
#include "engine/criteria/slip_events.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/criteria/contact_states.hpp"
#include "engine/criteria/window_checks.hpp"

namespace ctvsim::engine::criteria {

namespace {

// Rounding slack of stick durations: far below any time step, far above the rounding of t_s.
constexpr double kDurationSlack_s = 1e-9;

// The last sample of the event that leaves stick at FIRST: stuck stretches shorter than
// MIN_STICK_S between non-stuck samples are crossed.
std::size_t event_last_index(std::span<const double> t_s, std::span<const int> contact_state, std::size_t first,
                             double min_stick_s) {
  const std::size_t n = contact_state.size();
  std::size_t last = first;
  while (true) {
    while (last + 1 < n && contact_state[last + 1] != kStick) {
      ++last;
    }
    if (last + 1 == n) {
      return last;
    }
    std::size_t stuck_end = last + 1;  // last stuck sample of the stretch after the event so far
    while (stuck_end + 1 < n && contact_state[stuck_end + 1] == kStick) {
      ++stuck_end;
    }
    if (stuck_end + 1 == n || t_s[stuck_end + 1] - t_s[last + 1] >= min_stick_s - kDurationSlack_s) {
      return last;
    }
    last = stuck_end + 1;
  }
}

}  // namespace

std::vector<SlipEvent> find_slip_events(std::span<const double> t_s, std::span<const double> z_contact_W_m,
                                        std::span<const int> contact_state, double min_stick_s) {
  require_time_axis(t_s);
  const std::size_t n = t_s.size();
  require_signal("z_contact_W_m", z_contact_W_m, n);
  require_contact_states(contact_state, n);
  if (!std::isfinite(min_stick_s) || min_stick_s < 0.0) {
    throw std::invalid_argument("criteria: slip_min_stick_s = " + std::to_string(min_stick_s) +
                                "; allowed: a finite number >= 0 s");
  }
  std::vector<SlipEvent> events;
  std::size_t i = 0;
  while (i < n) {
    if (contact_state[i] == kStick) {
      ++i;
      continue;
    }
    SlipEvent event;
    event.first_index = i;
    event.last_index = event_last_index(t_s, contact_state, i, min_stick_s);
    event.open_at_start = event.first_index == 0;
    event.open_at_end = event.last_index + 1 == n;
    // The samples that bound the motion: the stuck ones around the event, or the window's edges.
    const std::size_t from = event.open_at_start ? event.first_index : event.first_index - 1;
    const std::size_t to = event.open_at_end ? event.last_index : event.last_index + 1;
    event.z_start_W_m = z_contact_W_m[from];
    event.z_end_W_m = z_contact_W_m[to];
    for (std::size_t k = from; k <= to; ++k) {
      event.size_m = std::max(event.size_m, std::abs(z_contact_W_m[k] - event.z_start_W_m));
      if (k > from) {
        event.path_length_m += std::abs(z_contact_W_m[k] - z_contact_W_m[k - 1]);
      }
    }
    events.push_back(event);
    i = event.last_index + 1;
  }
  return events;
}

}  // namespace ctvsim::engine::criteria
