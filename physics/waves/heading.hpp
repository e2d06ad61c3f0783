#pragma once
// The one place where the campaign's wave heading meets the database's propagation angle
// (docs/design/PHYSICS.md section 1). Heading: direction the waves come FROM relative to the bow,
// degrees, 0 = head seas, 90 = beam seas from starboard, 180 = following seas. Propagation angle: WAMIT
// BETA, direction of travel in the vessel/world frame, 0 = toward +x, radians, BETA = 180 deg - heading.

namespace ctvsim::waves {

// Propagation angle BETA (rad, wrapped to (-pi, pi]) of waves coming from heading_deg relative to the bow.
// @throws std::invalid_argument if heading_deg is not finite.
double propagation_angle_rad(double heading_deg);

// Coming-from heading relative to the bow (deg, wrapped to [0, 360)) of waves travelling toward beta_rad.
// @throws std::invalid_argument if beta_rad is not finite.
double heading_deg_from_propagation(double beta_rad);

}  // namespace ctvsim::waves
