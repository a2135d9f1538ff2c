#include "eval/version.hpp"

namespace slammot::eval {

const char* version() { return "0.1.0"; }

}  // namespace slammot::eval
