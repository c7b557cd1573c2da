#pragma once
/// The hull description of a case (bodies[].morison_members, environment) as generator input
/// (column_hull.hpp), with every geometry problem reported as an InputError at the member's key.
#include <vector>

#include "coral/hydro/column_hull.hpp"
#include "coral/io/case_model.hpp"

namespace coral::hydro {

/// Bodies of the case as hulls. Throws InputError (file:line:key) when a body has
/// hydrodynamics.wamit (the generating case must not), a non-zero orientation, no members, no
/// buoyant member at all, or when check_hull finds a problem (member above the water, below the
/// seabed, without section, overlapping another).
std::vector<HullBody> hull_bodies(const io::Case& c);

/// Generator options from the case: rho, g, depth, analysis.frequency.omega, and the output
/// headings (full circle with `heading_step_deg` plus the case headings, in [0, 360)).
HullOptions hull_options(const io::Case& c, double heading_step_deg = 15.0);

}  // namespace coral::hydro
