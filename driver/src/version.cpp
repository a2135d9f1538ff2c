#include "driver/version.hpp"

namespace slammot::driver {

const char* version() { return "0.1.0"; }

}  // namespace slammot::driver
