#pragma once
// The regression figures live in eval (driver/check/expected_figures.hpp), shared with
// `slammot check`; the tests name them in their own namespace.

#include "driver/check/expected_figures.hpp"

namespace slammot::test {

using eval::checkBounds;
using eval::checkClassBounds;
using eval::checkFigures;
using eval::ExpectedFigures;
using eval::MethodBounds;
using eval::parseExpectedFigures;

}  // namespace slammot::test
