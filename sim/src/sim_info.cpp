#include "sim/sim_info.hpp"

namespace slammot::sim {

const char* sumoVersionHint() { return "SUMO 1.15 (libsumo)"; }

}  // namespace slammot::sim
