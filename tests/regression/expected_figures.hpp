#pragma once
// The regression figures live in eval (driver/check/expected_figures.hpp), shared with
// `slammot check`; the tests name them in their own namespace.

#include "driver/check/expected_figures.hpp"

namespace slammot::test {

using driver::checkBounds;
using driver::checkClassBounds;
using driver::checkFigures;
using driver::ExpectedFigures;
using driver::MethodBounds;
using driver::parseExpectedFigures;

}  // namespace slammot::test
