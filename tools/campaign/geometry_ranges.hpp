// The physical ranges of the vessel and landing inputs (docs/campaign.md, "Physical ranges"): far
// beyond any crew transfer vessel and boat landing, far inside what the contact geometry (ODE), the
// static equilibrium and the time integration handle in double precision. A value outside is refused
// by the reader with the range in the message.
#pragma once

#include "tools/campaign/object_reader.hpp"

namespace ctvsim::campaign {

// Vessel (B frame: x forward, y port, z up, origin at the database's reference point).
inline const Interval kVesselCoordinate_m = Interval::closed(-100.0, 100.0);  // G, fender, propellers
inline const Interval kVesselMass_t = Interval::open_closed(0.0, 1e5);
inline const Interval kGyrationRadius_m = Interval::open_closed(0.0, 100.0);  // also bounds inertia_t_m2
inline const Interval kBollardPull_t = Interval::open_closed(0.0, 1000.0);
inline const Interval kFenderWidth_m = Interval::open_closed(0.0, 20.0);      // across the bow
inline const Interval kFenderRadius_m = Interval::open_closed(0.0, 5.0);      // of its section
inline const Interval kHeaveRestoring_kN_m = Interval::open_closed(0.0, 1e7);
inline const Interval kRotationRestoring_kN_m_rad = Interval::open_closed(0.0, 1e10);  // roll and pitch
inline const Interval kCouplingRestoring_kN_rad = Interval::closed(-1e10, 1e10);       // heave-pitch
inline const Interval kExtraDamping_SI = Interval::closed(0.0, 1e12);         // linear and quadratic, SI units

// Landing (W frame: origin on the still water level at the landing's centre line, z up).
inline const Interval kLandingCoordinate_m = Interval::closed(-100.0, 100.0);  // tube x, bottom and top z
inline const Interval kTubeDiameter_m = Interval::open_closed(0.0, 5.0);
inline const Interval kTubeSpacing_m = Interval::open_closed(0.0, 20.0);      // centre to centre
inline const Interval kPileDiameter_m = Interval::open_closed(0.0, 50.0);
inline const Interval kFenderDeflectionRange_m = Interval::closed(0.0, 5.0);   // compliant curve abscissae
inline const Interval kFenderForceRange_kN = Interval::closed(0.0, 1e5);       // compliant curve ordinates
inline const Interval kContactDamping_kN_s_m = Interval::closed(0.0, 1e6);
inline const Interval kFrictionCoefficient = Interval::closed(0.0, 10.0);    // mu_static, mu_dynamic
inline const Interval kStickSpeed_m_s = Interval::open_closed(0.0, 10.0);

}  // namespace ctvsim::campaign
