// JUnit XML of `slammot check`: counts, failure and error elements, escaping.

#include <gtest/gtest.h>

#include "driver/check/junit_xml.hpp"

namespace slammot::driver {
namespace {

TEST(JunitXml, CountsFailuresAndErrorsPerSuiteAndInAll) {
  JunitSuite a{"smoke", 1.5, {}};
  a.cases.push_back({"smoke.conf", "mota_min", "", "", "MOTA 0.9 >= 0.8"});
  a.cases.push_back({"smoke.conf", "hota_min", "smoke / conf: HOTA 0.4 < hota_min 0.5", "", "x"});
  JunitSuite b{"roundabout", 0.25, {{"roundabout", "run", "", "slammot run exited 1", "see log"}}};
  const std::string xml = junitXml("slammot check", {a, b});
  EXPECT_EQ(
      xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"slammot check\" "
                "tests=\"3\" failures=\"1\" errors=\"1\" time=\"1.750\">\n",
                0),
      0u)
      << xml;
  EXPECT_NE(
      xml.find("<testsuite name=\"smoke\" tests=\"2\" failures=\"1\" errors=\"0\" time=\"1.500\">"),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"smoke / conf: HOTA 0.4 &lt; hota_min 0.5\" "
                     "type=\"regression\">x</failure>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<system-out>MOTA 0.9 &gt;= 0.8</system-out>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error message=\"slammot run exited 1\" type=\"run\">see log</error>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("</testsuites>\n"), std::string::npos);
}

TEST(JunitXml, EscapesMarkupAndDropsControlCharacters) {
  EXPECT_EQ(xmlEscape("a<b & \"c\" 'd'>\x01\n"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;\n");
}

}  // namespace
}  // namespace slammot::driver
