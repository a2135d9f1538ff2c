#include "eval/kitti/score_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "text_table.hpp"

namespace slammot::eval {

std::optional<double> ScoreCalibration::apply(double raw) const {
  if (!std::isfinite(raw)) return std::nullopt;
  switch (kind) {
    case kIdentity:
      if (raw < 0.0 || raw > 1.0) return std::nullopt;
      return raw;
    case kSigmoid: return 1.0 / (1.0 + std::exp(-(scale * raw + offset)));
    case kLinear: return std::clamp(scale * raw + offset, 0.0, 1.0);
  }
  return std::nullopt;
}

ScoreCalibration parseScoreCalibration(const std::string& spec) {
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
  const auto bad = [&spec](const std::string& why) {
    return std::invalid_argument("score calibration '" + spec + "': " + why +
                                 " (use identity, sigmoid, sigmoid:SCALE:OFFSET or "
                                 "linear:SCALE:OFFSET)");
  };
  if (parts.empty()) throw bad("empty");
  ScoreCalibration cal;
  if (parts[0] == "identity") {
    if (parts.size() != 1) throw bad("identity takes no parameters");
    return cal;
  }
  if (parts[0] == "sigmoid") {
    cal.kind = ScoreCalibration::kSigmoid;
    if (parts.size() == 1) return cal;
  } else if (parts[0] == "linear") {
    cal.kind = ScoreCalibration::kLinear;
  } else {
    throw bad("unknown kind '" + parts[0] + "'");
  }
  if (parts.size() != 3) throw bad("expected KIND:SCALE:OFFSET");
  if (!kitti_detail::parseFiniteDouble(parts[1], cal.scale)) throw bad("scale is not a number");
  if (!kitti_detail::parseFiniteDouble(parts[2], cal.offset)) throw bad("offset is not a number");
  if (cal.scale == 0.0) throw bad("scale must not be zero");
  return cal;
}

std::string toString(const ScoreCalibration& calibration) {
  if (calibration.kind == ScoreCalibration::kIdentity) return "identity";
  std::ostringstream out;
  out.precision(17);
  out << (calibration.kind == ScoreCalibration::kSigmoid ? "sigmoid" : "linear") << ':'
      << calibration.scale << ':' << calibration.offset;
  return out.str();
}

}  // namespace slammot::eval
