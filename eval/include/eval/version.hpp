#pragma once

namespace slammot::eval {

/// Project version, as CMake's project() states it.
const char* version();

}  // namespace slammot::eval
