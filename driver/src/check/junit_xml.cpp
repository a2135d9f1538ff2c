#include "driver/check/junit_xml.hpp"

#include <cstdio>

namespace slammot::driver {
namespace {

struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0;
  double time_s = 0.0;
};

Counts count(const JunitSuite& s) {
  Counts c;
  c.tests = s.cases.size();
  c.time_s = s.time_s;
  for (const auto& k : s.cases) {
    if (!k.error.empty())
      ++c.errors;
    else if (!k.failure.empty())
      ++c.failures;
  }
  return c;
}

std::string attrs(const std::string& name, const Counts& c) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "\" tests=\"%zu\" failures=\"%zu\" errors=\"%zu\" time=\"%.3f\"",
                c.tests, c.failures, c.errors, c.time_s);
  return "name=\"" + xmlEscape(name) + buf;
}

std::string testcase(const JunitCase& k) {
  std::string out = "    <testcase classname=\"" + xmlEscape(k.classname) + "\" name=\"" +
                    xmlEscape(k.name) + "\"";
  if (!k.error.empty())
    return out + ">\n      <error message=\"" + xmlEscape(k.error) + "\" type=\"run\">" +
           xmlEscape(k.detail) + "</error>\n    </testcase>\n";
  if (!k.failure.empty())
    return out + ">\n      <failure message=\"" + xmlEscape(k.failure) + "\" type=\"regression\">" +
           xmlEscape(k.detail) + "</failure>\n    </testcase>\n";
  if (!k.detail.empty())
    return out + ">\n      <system-out>" + xmlEscape(k.detail) + "</system-out>\n    </testcase>\n";
  return out + "/>\n";
}

}  // namespace

std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 forbids most control characters even escaped.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

std::string junitXml(const std::string& name, const std::vector<JunitSuite>& suites) {
  Counts total;
  std::string body;
  for (const auto& s : suites) {
    const Counts c = count(s);
    total.tests += c.tests;
    total.failures += c.failures;
    total.errors += c.errors;
    total.time_s += c.time_s;
    body += "  <testsuite " + attrs(s.name, c) + ">\n";
    for (const auto& k : s.cases) body += testcase(k);
    body += "  </testsuite>\n";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites " + attrs(name, total) + ">\n" +
         body + "</testsuites>\n";
}

}  // namespace slammot::driver
