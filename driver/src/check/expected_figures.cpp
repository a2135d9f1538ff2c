#include "driver/check/expected_figures.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "driver/run/method_names.hpp"

namespace slammot::driver {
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
    if (key == "mota_min")
      b.mota_min = finiteNumber(kv.second, where, path);
    else if (key == "hota_min")
      b.hota_min = finiteNumber(kv.second, where, path);
    else if (key == "idsw_max")
      b.idsw_max = nonNegativeInt(kv.second, where, path);
    else if (key == "ate_rmse_max_m")
      b.ate_rmse_max_m = finiteNumber(kv.second, where, path);
    else
      fail(where, path, "unknown key (known: mota_min, hota_min, idsw_max, ate_rmse_max_m)");
  }
  return b;
}

/// `classes:`: class name -> method -> bounds.
void parseClasses(const YAML::Node& node, const std::string& where, ExpectedFigures& fig) {
  if (!node.IsMap()) fail(where, "classes", "expected a map of class names");
  for (const auto& kv : node) {
    const std::string cls = kv.first.as<std::string>();
    const std::string path = "classes." + cls;
    if (cls != "car" && cls != "pedestrian" && cls != "cyclist")
      fail(where, path, "unknown class (known: car, pedestrian, cyclist)");
    if (!kv.second.IsMap() || kv.second.size() == 0) fail(where, path, "expected a map of methods");
    for (const auto& mk : kv.second) {
      const std::string method = mk.first.as<std::string>();
      if (!isMethodName(method)) fail(where, path + "." + method, "unknown method name");
      fig.classes[cls][method] = parseBounds(mk.second, where, path + "." + method);
    }
  }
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
  return parseExpectedFigures(root, where);
}

ExpectedFigures parseExpectedFigures(const YAML::Node& root, const std::string& where) {
  if (!root || !root.IsMap())
    throw std::invalid_argument(where + ": expected: missing or not a map");
  ExpectedFigures fig;
  bool have_frames = false;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "frames") {
      fig.frames = nonNegativeInt(kv.second, where, key);
      if (fig.frames == 0) fail(where, key, "must be > 0");
      have_frames = true;
    } else if (isMethodName(key)) {
      fig.methods[key] = parseBounds(kv.second, where, key);
    } else if (key == "classes") {
      parseClasses(kv.second, where, fig);
    } else {
      fail(where, key, "unknown key (known: frames, classes and the method names)");
    }
  }
  if (!have_frames) fail(where, "frames", "missing (the shortened run's length)");
  if (fig.methods.empty()) throw std::invalid_argument(where + ": expected: no method figures");
  return fig;
}

std::vector<BoundCheck> checkBounds(const std::string& scenario, const MethodScores& s,
                                    const MethodBounds& b) {
  std::vector<BoundCheck> out;
  const std::string who = scenario + " / " + s.method + ": ";
  // `passed` is written as ok-comparison so that a NaN figure fails.
  auto add = [&](const char* bound, const char* label, double measured, double threshold,
                 bool passed, bool at_least, int digits, const char* unit) {
    const char* op = at_least ? (passed ? " >= " : " < ") : (passed ? " <= " : " > ");
    out.push_back({bound, measured, threshold, passed,
                   who + label + " " + fixed(measured, digits) + unit + op + bound + " " +
                       fixed(threshold, digits) + unit});
  };
  if (b.mota_min) add("mota_min", "MOTA", s.mota, *b.mota_min, s.mota >= *b.mota_min, true, 4, "");
  if (b.hota_min) add("hota_min", "HOTA", s.hota, *b.hota_min, s.hota >= *b.hota_min, true, 4, "");
  if (b.idsw_max) add("idsw_max", "IDSW", s.idsw, *b.idsw_max, s.idsw <= *b.idsw_max, false, 0, "");
  if (b.ate_rmse_max_m)
    add("ate_rmse_max_m", "ATE RMSE", s.ate_rmse, *b.ate_rmse_max_m,
        s.ate_rmse <= *b.ate_rmse_max_m, false, 3, " m");
  return out;
}

std::vector<BoundCheck> checkClassBounds(const std::string& scenario, const MethodScores& s,
                                         const ExpectedFigures& expected) {
  std::vector<BoundCheck> out;
  for (const auto& [cls, methods] : expected.classes) {
    const auto b = methods.find(s.method);
    if (b == methods.end()) continue;
    MethodScores c;  // NaN figures and an impossible IDSW: a class not scored fails every bound
    c.idsw = std::numeric_limits<int>::max();
    for (const ClassScores& e : s.classes)
      if (e.name == cls) c = e.scores;
    c.method = s.method + " / " + cls;
    for (BoundCheck& check : checkBounds(scenario, c, b->second)) {
      check.bound = "classes." + cls + "." + check.bound;  // the key path in the expected block
      out.push_back(std::move(check));
    }
  }
  return out;
}

std::vector<std::string> checkFigures(const std::string& scenario, const MethodScores& s,
                                      const MethodBounds& b) {
  std::vector<std::string> broken;
  for (const BoundCheck& c : checkBounds(scenario, s, b))
    if (!c.passed) broken.push_back(c.message);
  return broken;
}

}  // namespace slammot::driver
