#pragma once
// JUnit XML (the dialect Jenkins, GitLab and GitHub test reporters read): <testsuites> with one
// <testsuite> per scenario and one <testcase> per method and bound; a broken bound is a
// <failure>, a run that gave no figures an <error>.

#include <string>
#include <vector>

namespace slammot::driver {

struct JunitCase {
  std::string classname;  ///< "smoke.conf"
  std::string name;       ///< "mota_min"
  std::string failure;    ///< Non-empty: the case failed; the failure's message.
  std::string error;      ///< Non-empty: the case could not be checked; the error's message.
  std::string detail;     ///< Body of the failure/error element, or the passing case's system-out.
};

struct JunitSuite {
  std::string name;
  double time_s = 0.0;
  std::vector<JunitCase> cases;
};

/// The whole document, UTF-8, with counts (tests, failures, errors) on every suite and the root.
std::string junitXml(const std::string& name, const std::vector<JunitSuite>& suites);

/// `text` with &, <, >, " and ' escaped (and control characters other than tab/newline dropped).
std::string xmlEscape(const std::string& text);

}  // namespace slammot::driver
