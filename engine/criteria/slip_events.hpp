// Slip events of the fender on the landing (docs/design/PHYSICS.md section 5).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace ctvsim::engine::criteria {

// One continuous slide of the fender: from the sample it leaves stick (slides or comes off the
// landing) to the last sample before it is held again for at least the minimum stick time. Stops
// shorter than that lie inside the event.
struct SlipEvent {
  std::size_t first_index = 0;       // first sample not stuck
  std::size_t last_index = 0;        // last sample not stuck (short stops may lie in between)
  double z_start_W_m = 0.0;          // contact point height where the event starts (W frame)
  double z_end_W_m = 0.0;            // contact point height where it ends (W frame)
  double size_m = 0.0;               // largest excursion |z_c - z_start| over the event
  double path_length_m = 0.0;        // sum of |dz_c| over the event (distance travelled)
  bool open_at_start = false;        // under way when the window starts (no stuck sample before it)
  bool open_at_end = false;          // still under way when the window ends (no stuck sample after it)
};

// The slip events of a window. Each sample's state holds for one step, until the next sample (as
// stick_fraction counts it), so a stretch of stuck samples from a to b lasts t[b + 1] - t[a]. A stretch
// shorter than min_stick_s between two non-stuck samples (a slide reversing through zero velocity, or
// held for a step or two) does not end the event; min_stick_s = 0 lets any stuck sample end it. A
// stuck stretch that reaches the window's end ends the event whatever its length (the window cannot
// show it to be short). Durations are compared with 1e-9 s of slack, so that 10 steps of 0.01 s count
// as 0.1 s despite the rounding of t. An event's start and end heights are those of the stuck samples
// just before and just after it (z_c is constant while stuck, so that is where the fender was held); an
// event open at a window edge uses the edge sample instead, so a run that starts or ends mid-slip still
// counts the sliding seen inside the window.
// Throws std::invalid_argument when t_s is not a strictly increasing finite axis, a signal's length
// differs from it, a state is not 0/1/2, or min_stick_s is not a finite number >= 0.
std::vector<SlipEvent> find_slip_events(std::span<const double> t_s, std::span<const double> z_contact_W_m,
                                        std::span<const int> contact_state, double min_stick_s);

}  // namespace ctvsim::engine::criteria
