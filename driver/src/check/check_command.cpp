#include "driver/check/check_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "driver/check/expected_figures.hpp"
#include "driver/check/junit_xml.hpp"
#include "driver/run/method_names.hpp"
#include "driver/run/resolved_run.hpp"
#include "driver/run/results_json.hpp"
#include "driver/run/run_folder.hpp"
#include "driver/run/stop_signal.hpp"
#include "driver/sweep/process_pool.hpp"
#include "eval/run_paths.hpp"
#include "sim/scenario/scenario_file.hpp"

namespace fs = std::filesystem;

namespace slammot::driver {
namespace {

struct Target {
  std::string arg;  ///< As given (name or path): passed on to `slammot run`.
  std::string name;
  std::string where;  ///< The scenario file, for messages.
  ExpectedFigures expected;
  fs::path run_dir;
};

std::string selfExecutable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot find the slammot executable (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

/// The checked methods in table order.
std::vector<std::string> methodsOf(const ExpectedFigures& e) {
  std::vector<std::string> out;
  for (const auto& m : allMethodNames())
    if (e.methods.count(m)) out.push_back(m);
  return out;
}

/// "conf,ab3dmot": the --method of the run.
std::string methodList(const ExpectedFigures& e) {
  std::string methods;
  for (const auto& m : methodsOf(e)) methods += (methods.empty() ? "" : ",") + m;
  return methods;
}

/// What runSpec passes to `slammot run`, as the run resolves it.
RunOptions runOptions(const Target& t) {
  RunOptions o;
  o.scenario = t.arg;
  o.methods = methodList(t.expected);
  o.frames = t.expected.frames;
  return o;
}

/// Every scenario loads, has a valid `expected:` block and resolves (resolved_run.hpp) before
/// anything runs.
std::vector<Target> resolveTargets(const CheckOptions& o, const fs::path& out_dir) {
  if (o.all == !o.scenarios.empty()) throw std::invalid_argument("give SCENARIO ... or --all");
  std::vector<Target> targets;
  for (const auto& arg : o.all ? committedScenarioNames() : o.scenarios) {
    const sim::ScenarioFile file = sim::loadScenarioFile(arg);
    const sim::Scenario& s = file.scenario;
    Target t{arg, s.name, s.file.string(), {}, {}};
    if (!file.yaml["expected"])
      throw std::invalid_argument(t.where + ": no expected: block to check against");
    t.expected = parseExpectedFigures(file.yaml["expected"], t.where);
    resolveRun(file, runOptions(t));  // the run's configuration is valid before any run starts
    t.run_dir = out_dir / s.name;
    for (int n = 2; std::any_of(targets.begin(), targets.end(),
                                [&](const Target& x) { return x.run_dir == t.run_dir; });
         ++n)
      t.run_dir = out_dir / (s.name + "-" + std::to_string(n));
    targets.push_back(std::move(t));
  }
  if (targets.empty()) throw std::invalid_argument("no scenario to check");
  return targets;
}

ProcessSpec runSpec(const Target& t, const std::string& binary) {
  return {
      {binary, "run", t.arg, "--method", methodList(t.expected), "--frames",
       std::to_string(t.expected.frames), "--out", t.run_dir.string(), "--quiet", "--no-report"},
      t.run_dir.string() + ".log"};
}

JunitCase errorCase(const Target& t, const std::string& name, const std::string& message,
                    const std::string& detail) {
  return {t.name, name, "", message, detail};
}

/// Why the run gives no figures to check ("" when it does), filling `results`.
std::string readRun(const Target& t, int status, RunResults& results) {
  if (status != 0) return "slammot run exited " + std::to_string(status);
  try {
    results = readRunResults((t.run_dir / "results.json").string());
    std::ifstream in(t.run_dir / "run_config.json");
    const int frames = nlohmann::json::parse(in).at("frames").get<int>();
    if (frames != t.expected.frames)
      return "the run ended after " + std::to_string(frames) + " of " +
             std::to_string(t.expected.frames) + " frames";
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/// The run's figures against the bounds, one case per method and bound, each printed as it is
/// decided; a run without figures is one error case.
std::vector<JunitCase> verdicts(const Target& t, int status, bool quiet, std::ostream& out) {
  const std::string log = t.run_dir.string() + ".log";
  RunResults results;
  const std::string problem = readRun(t, status, results);
  if (!problem.empty()) {
    out << "ERROR " << t.name << ": " << problem << " (see " << log << ")\n";
    return {errorCase(t, "run", problem, "see " + log)};
  }
  std::vector<JunitCase> cases;
  const std::string frames = " (first " + std::to_string(t.expected.frames) + " frames)";
  for (const auto& method : methodsOf(t.expected)) {
    const auto s = std::find_if(results.methods.begin(), results.methods.end(),
                                [&](const MethodScores& m) { return m.method == method; });
    if (s == results.methods.end()) {
      out << "ERROR " << t.name << " / " << method << ": no figures in results.json\n";
      cases.push_back(errorCase(t, method, "no figures for " + method + " in results.json", log));
      continue;
    }
    std::vector<BoundCheck> checks = checkBounds(t.name, *s, t.expected.methods.at(method));
    for (BoundCheck& c : checkClassBounds(t.name, *s, t.expected)) checks.push_back(std::move(c));
    for (const BoundCheck& c : checks) {
      char numbers[160];
      std::snprintf(numbers, sizeof(numbers), "measured %.6g, threshold %.6g (%s)", c.measured,
                    c.threshold, c.bound.c_str());
      if (!c.passed || !quiet) out << (c.passed ? "PASS  " : "FAIL  ") << c.message << "\n";
      cases.push_back({t.name + "." + method, c.bound, c.passed ? "" : c.message, "",
                       c.message + frames + ": " + numbers});
    }
  }
  return cases;
}

JunitSuite checkOne(const Target& t, const std::string& binary, bool quiet, std::ostream& out) {
  out << "check " << t.name << ": " << t.expected.frames << " frames, "
      << methodsOf(t.expected).size() << " methods (run folder " << t.run_dir.string() << ")"
      << std::endl;  // flushed: a CI log shows which scenario runs during the minutes it takes
  const auto t0 = std::chrono::steady_clock::now();
  const int status = runProcessPool({runSpec(t, binary)}, 1).front();
  JunitSuite suite{t.name, 0.0, {}};
  suite.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  suite.cases = verdicts(t, status, quiet, out);
  out.flush();
  return suite;
}

}  // namespace

std::vector<std::string> committedScenarioNames() {
  std::vector<std::string> names;
  const fs::path root = sim::scenariosDir();
  if (!fs::is_directory(root))
    throw std::runtime_error("scenario folder " + root.string() + " not found");
  for (const auto& entry : fs::directory_iterator(root))
    if (entry.is_directory() && fs::is_regular_file(entry.path() / "scenario.yaml"))
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

int checkCommand(const CheckOptions& o, std::ostream& out, std::ostream& err) {
  const fs::path dir = o.out_dir.empty()
                           ? eval::defaultRunDir(fs::current_path(), "check", std::time(nullptr))
                           : o.out_dir;
  std::vector<Target> targets;
  try {
    targets = resolveTargets(o, dir);
  } catch (const std::exception& e) {
    err << "slammot check: error: " << e.what() << "\n";
    return 2;
  }
  try {
    RunFolder folder(dir, false, "check", FolderClaim::kAsIs);
    const std::string binary = o.binary.empty() ? selfExecutable() : o.binary;
    std::vector<JunitSuite> suites;
    std::size_t cases = 0, broken = 0;
    for (const Target& t : targets) {
      suites.push_back(checkOne(t, binary, o.quiet, out));
      for (const auto& k : suites.back().cases) {
        ++cases;
        if (!k.failure.empty() || !k.error.empty()) ++broken;
      }
    }
    if (!o.junit.empty()) {
      eval::writeFileAtomic(o.junit, junitXml("slammot check", suites));
      out << "JUnit XML: " << o.junit.string() << "\n";
    }
    out << "check: " << (broken ? "REGRESSION: " : "ok: ") << cases - broken << " of " << cases
        << " checks pass in " << targets.size() << " scenario(s)\n";
    throwIfStopped();
    folder.complete();
    return broken == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    err << "slammot check: error: " << e.what() << "\n";
    return failureExitCode(1);
  }
}

}  // namespace slammot::driver
