#include "driver/sweep/study.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "sim/scenario/text_file.hpp"

#include "driver/run/core_settings.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/yaml_overrides.hpp"
#include "sim/scenario/scenario.hpp"

namespace slammot::driver {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& msg) {
  throw std::invalid_argument(where + ": key '" + key + "': " + msg);
}

void checkKeys(const YAML::Node& node, const std::set<std::string>& known, const std::string& where,
               const std::string& prefix) {
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      fail(where, prefix + "?", "a key must be a plain name, not a list or map");
    const std::string key = kv.first.as<std::string>();
    if (known.count(key)) continue;
    const YAML::Mark m = kv.first.Mark();
    fail(m.is_null()
             ? where
             : where + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1),
         prefix + key, "unknown key");
  }
}

/// A list of scalars, or a range {from, to[, step]} of integers.
std::vector<std::string> scalarList(const YAML::Node& node, const std::string& where,
                                    const std::string& key) {
  std::vector<std::string> out;
  if (node.IsSequence()) {
    for (const auto& v : node) {
      if (!v.IsScalar()) fail(where, key, "expected a list of scalars");
      out.push_back(v.as<std::string>());
    }
  } else if (node.IsMap()) {
    checkKeys(node, {"from", "to", "step"}, where, key + ".");
    if (!node["from"] || !node["to"]) fail(where, key, "a range needs 'from' and 'to'");
    try {
      const long from = node["from"].as<long>(), to = node["to"].as<long>();
      const long step = node["step"] ? node["step"].as<long>() : 1;
      if (step <= 0) fail(where, key + ".step", "must be positive");
      for (long v = from; v <= to; v += step) out.push_back(std::to_string(v));
    } catch (const YAML::Exception&) {
      fail(where, key, "range bounds must be integers");
    }
  } else if (node.IsScalar()) {
    out.push_back(node.as<std::string>());
  } else {
    fail(where, key, "expected a list, a range {from, to} or a scalar");
  }
  if (out.empty()) fail(where, key, "no values");
  return out;
}

/// A tracker/odometry/joint override goes through the core's field table and validators now, on
/// the study's methods, so a misspelt key or a bad value fails before any job runs.
void checkCoreSet(const std::string& set, const std::string& methods, const std::string& where) {
  const SetOverride o = parseSetOverride(set);
  if (!isCoreBlock(o.block)) return;
  CoreBlocks core;
  setYamlKey(coreBlock(core, o.block), o.path, o.value, where);
  resolveMethods(parseMethodSelection(methods), core, where);
}

YAML::Node parseRoot(const std::string& yaml_text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null()) throw std::invalid_argument(where + ": does not parse: " + e.what());
    throw std::invalid_argument(where + ":" + std::to_string(e.mark.line + 1) + ":" +
                                std::to_string(e.mark.column + 1) + ": does not parse: " + e.msg);
  }
  if (!root.IsMap()) throw std::invalid_argument(where + ": a study is a YAML mapping");
  try {
    sim::rejectDuplicateYamlKeys(yaml_text, where);  // yaml-cpp would keep the first silently
  } catch (const sim::ScenarioError& e) {
    throw std::invalid_argument(e.what());
  }
  return root;
}

std::string methodsOf(const YAML::Node& node, const std::string& where) {
  std::string sel;
  for (const auto& m : scalarList(node, where, "methods")) sel += (sel.empty() ? "" : ",") + m;
  try {
    parseMethodSelection(sel);
  } catch (const std::invalid_argument& e) {
    fail(where, "methods", e.what());
  }
  return sel;
}

int framesOf(const YAML::Node& node, const std::string& where) {
  int frames = 0;
  try {
    frames = node.as<int>();
  } catch (const YAML::Exception&) {
    fail(where, "frames", "expected an integer");
  }
  if (frames < 0) fail(where, "frames", "must be >= 0");
  return frames;
}

std::vector<std::uint64_t> seedsOf(const YAML::Node& node, const std::string& where) {
  const std::vector<std::string> seeds =
      node ? scalarList(node, where, "seeds") : std::vector<std::string>{"1"};
  std::vector<std::uint64_t> out;
  for (const auto& v : seeds) {
    try {
      out.push_back(std::stoull(v));
    } catch (const std::exception&) {
      fail(where, "seeds", "'" + v + "' is not a non-negative integer");
    }
  }
  return out;
}

StudyAxis axisOf(const YAML::Node& a, const std::string& key, const std::string& methods,
                 const std::string& where) {
  if (!a.IsMap()) fail(where, key, "expected {name, set, values}");
  checkKeys(a, {"name", "set", "flag", "values"}, where, key + ".");
  for (const char* k : {"name", "values"})
    if (!a[k]) fail(where, key + "." + k, "missing");
  if (!a["set"] == !a["flag"]) fail(where, key, "give exactly one of 'set' and 'flag'");
  StudyAxis axis{a["name"].as<std::string>(), a["set"] ? a["set"].as<std::string>() : "",
                 a["flag"] ? a["flag"].as<std::string>() : "",
                 scalarList(a["values"], where, key + ".values")};
  if (!axis.flag.empty() && !isStudyFlag(axis.flag))
    fail(where, key + ".flag",
         "'" + axis.flag + "' (expected --gap-length, --gap-start or --gap-period)");
  if (!axis.set_key.empty()) {
    try {
      parseSetOverride(axis.set_key + "=0");
    } catch (const std::invalid_argument& e) {
      fail(where, key + ".set", e.what());
    }
    for (const auto& v : axis.values) checkCoreSet(axis.set_key + "=" + v, methods, where);
  }
  return axis;
}

void readAxes(const YAML::Node& node, const std::string& where, Study& s) {
  if (!node.IsSequence()) fail(where, "axes", "expected a list");
  std::set<std::string> names;
  int i = 0;
  for (const auto& a : node) {
    const std::string key = "axes[" + std::to_string(i++) + "]";
    StudyAxis axis = axisOf(a, key, s.methods, where);
    if (!names.insert(axis.name).second || axis.name == "seed" || axis.name == "method")
      fail(where, key + ".name", "'" + axis.name + "' is reserved or used twice");
    s.axes.push_back(std::move(axis));
  }
}

/// One `fixed:` entry: a switch, a study flag with its value, or a BLOCK.KEY set.
void readFixed(const std::string& key, const YAML::Node& v, const std::string& where, Study& s) {
  YAML::Emitter value;
  value << YAML::Flow << v;
  if (isStudySwitch(key)) {
    const std::string on = v.IsScalar() ? v.as<std::string>() : "";
    if (on != "true" && on != "false") fail(where, "fixed." + key, "expected true or false");
    if (on == "true") s.fixed_flags.push_back(key);
    return;
  }
  if (key.rfind("--", 0) == 0) {
    if (!isStudyFlag(key)) fail(where, "fixed." + key, "not a flag a study may pass");
    s.fixed_flags.push_back(key);
    s.fixed_flags.push_back(value.c_str());
    return;
  }
  const std::string set = key + "=" + value.c_str();
  try {
    parseSetOverride(set);
  } catch (const std::invalid_argument& e) {
    fail(where, "fixed." + key, e.what());
  }
  checkCoreSet(set, s.methods, where);
  s.fixed.push_back(set);
}

}  // namespace

bool isStudyFlag(const std::string& flag) {
  return flag == "--gap-length" || flag == "--gap-start" || flag == "--gap-period";
}

bool isStudySwitch(const std::string& flag) {
  return flag == "--gt-ego" || flag == "--keep-dynamic-points";
}

Study parseStudy(const std::string& yaml_text, const std::string& where) {
  const YAML::Node root = parseRoot(yaml_text, where);
  checkKeys(root, {"scenario", "methods", "frames", "seeds", "axes", "fixed", "curve_axis"}, where,
            "");
  Study s;
  if (!root["scenario"]) fail(where, "scenario", "missing");
  s.scenario = root["scenario"].as<std::string>();
  if (root["methods"]) s.methods = methodsOf(root["methods"], where);
  if (root["frames"]) s.frames = framesOf(root["frames"], where);
  s.seeds = seedsOf(root["seeds"], where);
  if (root["axes"]) readAxes(root["axes"], where, s);
  if (const YAML::Node fixed = root["fixed"]) {
    if (!fixed.IsMap()) fail(where, "fixed", "expected a mapping BLOCK.KEY: value");
    for (const auto& kv : fixed) {
      if (!kv.first.IsScalar())
        fail(where, "fixed", "a key must be a plain name, not a list or map");
      readFixed(kv.first.as<std::string>(), kv.second, where, s);
    }
  }
  if (root["curve_axis"]) {
    s.curve_axis = root["curve_axis"].as<std::string>();
    bool found = false;
    for (const auto& a : s.axes) found = found || a.name == s.curve_axis;
    if (!found) fail(where, "curve_axis", "'" + s.curve_axis + "' is not an axis name");
  }
  return s;
}

Study loadStudy(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read study file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string why_not = sim::whyNotText(ss.str());
  if (!why_not.empty())
    throw std::invalid_argument(path + ": not a text file (" + why_not +
                                "): a study YAML file "
                                "must be text");
  Study s = parseStudy(ss.str(), path);
  s.name = std::filesystem::path(path).stem().string();
  return s;
}

}  // namespace slammot::driver
