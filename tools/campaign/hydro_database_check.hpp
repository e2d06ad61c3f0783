// Checks the vessel's hydrodynamic database before anything runs: its files exist, parse with the
// WAMIT reader (physics/hydro), hold the vessel's body and every free DOF.
#pragma once

#include <cstddef>
#include <limits>

#include "engine/case_spec.hpp"
#include "tools/campaign/file_source.hpp"
#include "tools/campaign/object_reader.hpp"

namespace ctvsim::campaign {

// What the campaign's other checks need of the vessel's hydrodynamic database.
struct DatabaseExtent {
  std::size_t frequencies = 0;                                  // radiation frequencies; 0: did not parse
  double omega_min_rad_s = std::numeric_limits<double>::quiet_NaN();  // lowest wave frequency
  double omega_max_rad_s = std::numeric_limits<double>::quiet_NaN();  // highest wave frequency
};

// Reports at VESSEL's /hydro/database (and /hydro/body, /hydro/drift_database):
// - PREFIX.1 (added mass, damping) or PREFIX.3 / PREFIX.2 (excitation) not readable in FILES;
// - PREFIX.hst missing while a free heave, roll or pitch has no restoring override;
// - the files not parsing as WAMIT output (physics/hydro reader, scaled with SITE's density and g);
// - a water depth in the database's .out other than the site's;
// - the body index beyond the database's bodies;
// - a free DOF without its diagonal radiation entry at every frequency, or its excitation at every
//   (frequency, heading) (hydro::require_complete, one error per DOF);
// - a free heave, roll or pitch with no restoring (.hst term <= 0 and no override);
// - a drift database with neither PREFIX.9 (pressure integration) nor PREFIX.8 (momentum).
// Returns what the campaign's other checks need of the database (empty when it did not parse).
DatabaseExtent check_hydro_database(const engine::VesselSpec& spec, const engine::SiteSpec& site,
                                 const ObjectReader& vessel, const FileSource& files);

}  // namespace ctvsim::campaign
