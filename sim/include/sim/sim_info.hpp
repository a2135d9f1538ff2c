#pragma once

namespace slammot::sim {

/// Version string of the SUMO build libsumo reports (for run metadata).
const char* sumoVersionHint();

}  // namespace slammot::sim
