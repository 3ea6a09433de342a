#pragma once
// A bar chart of the testing grounds as a standalone SVG: Mote's particle
// count next to the thesis's for each of the twelve simulations, on a log scale
// (the counts span four orders of magnitude).

#include <string>
#include <vector>

#include "testing_grounds.hpp"

namespace mote::bench {

std::string testing_grounds_svg(const std::vector<GroundResult>& results, const std::string& title);

}  // namespace mote::bench
