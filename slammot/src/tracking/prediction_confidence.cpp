#include "slammot/tracking/prediction_confidence.hpp"

#include <algorithm>

namespace slammot {

double predictConfidence(double c_prev, double alpha) { return (1.0 - alpha) * c_prev; }  // Eq. 1

double matchedConfidence(double c_hat, double c_det, double alpha) {
  return c_hat + alpha * std::clamp(c_det, 0.0, 1.0);  // Eq. 7
}

}  // namespace slammot
