// polyview pano: the checks of four SRF clicks that need no geometry (inside the view, distinct,
// not collinear with O); solve_srf runs them first.
#pragma once

#include <string>

#include "pano/srf.h"

namespace pv {

// Throws InputError (file `source`, where = the points involved) on the first degenerate click.
void check_srf_clicks(const PinholeCamera& camera, const SrfClicks& clicks, const std::string& source);

}  // namespace pv
