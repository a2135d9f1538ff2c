#include "expected_figures.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "eval/run/method_names.hpp"

namespace slammot::test {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& what) {
  throw std::invalid_argument(where + ": expected." + key + ": " + what);
}

double finiteNumber(const YAML::Node& node, const std::string& where, const std::string& key) {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v))
    fail(where, key, "expected a finite number");
  return v;
}

int nonNegativeInt(const YAML::Node& node, const std::string& where, const std::string& key) {
  int v = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, v) || v < 0)
    fail(where, key, "expected an integer >= 0");
  return v;
}

MethodBounds parseBounds(const YAML::Node& node, const std::string& where,
                         const std::string& method) {
  if (!node.IsMap()) fail(where, method, "expected a map of bounds");
  MethodBounds b;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string path = method + "." + key;
    if (key == "mota_min") b.mota_min = finiteNumber(kv.second, where, path);
    else if (key == "hota_min") b.hota_min = finiteNumber(kv.second, where, path);
    else if (key == "idsw_max") b.idsw_max = nonNegativeInt(kv.second, where, path);
    else if (key == "ate_rmse_max_m") b.ate_rmse_max_m = finiteNumber(kv.second, where, path);
    else fail(where, path, "unknown key (known: mota_min, hota_min, idsw_max, ate_rmse_max_m)");
  }
  return b;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

ExpectedFigures parseExpectedFigures(const std::string& yaml_text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(where + ": expected: does not parse: " + e.what());
  }
  if (!root.IsMap()) throw std::invalid_argument(where + ": expected: missing or not a map");
  ExpectedFigures fig;
  bool have_frames = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "frames") {
      fig.frames = nonNegativeInt(kv.second, where, key);
      if (fig.frames == 0) fail(where, key, "must be > 0");
      have_frames = true;
    } else if (eval::isMethodName(key)) {
      fig.methods[key] = parseBounds(kv.second, where, key);
    } else {
      fail(where, key, "unknown key (known: frames and the method names)");
    }
  }
  if (!have_frames) fail(where, "frames", "missing (the shortened run's length)");
  if (fig.methods.empty()) throw std::invalid_argument(where + ": expected: no method figures");
  return fig;
}

std::vector<std::string> checkFigures(const std::string& scenario, const eval::MethodScores& s,
                                      const MethodBounds& b) {
  std::vector<std::string> broken;
  const std::string who = scenario + " / " + s.method + ": ";
  // Written as !(ok) so that a NaN figure fails.
  if (b.mota_min && !(s.mota >= *b.mota_min))
    broken.push_back(who + "MOTA " + fixed(s.mota, 4) + " < mota_min " + fixed(*b.mota_min, 4));
  if (b.hota_min && !(s.hota >= *b.hota_min))
    broken.push_back(who + "HOTA " + fixed(s.hota, 4) + " < hota_min " + fixed(*b.hota_min, 4));
  if (b.idsw_max && s.idsw > *b.idsw_max)
    broken.push_back(who + "IDSW " + std::to_string(s.idsw) + " > idsw_max " +
                     std::to_string(*b.idsw_max));
  if (b.ate_rmse_max_m && !(s.ate_rmse <= *b.ate_rmse_max_m))
    broken.push_back(who + "ATE RMSE " + fixed(s.ate_rmse, 3) + " m > ate_rmse_max_m " +
                     fixed(*b.ate_rmse_max_m, 3) + " m");
  return broken;
}

}  // namespace slammot::test
