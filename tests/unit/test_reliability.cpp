// Issue 15 "Nothing silent" (docs/input-checks.md): the parameter-file rules it added
// and the randomized parameter-file test.  Label: unit;reliability.
#include <gtest/gtest.h>

#include <string>

#include "vepd/param_file.h"

using namespace vepd;

namespace {

const std::string kHead = "asphalt-dem-parameters 1\nunits si\n";

// The parser refuses `text` with a ParameterFileError at `line` of case.vepd whose message
// has `phrase`.
::testing::AssertionResult refused(const std::string& text, int line, const std::string& phrase) {
  try {
    parse_parameter_text(text, "case.vepd");
  } catch (const ParameterFileError& e) {
    const std::string msg = e.what();
    if (e.line() == line && msg.rfind("case.vepd:" + std::to_string(line) + ": ", 0) == 0 &&
        msg.find(phrase) != std::string::npos)
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "refused, but: " << msg;
  }
  return ::testing::AssertionFailure() << "accepted";
}

// Item 5: 'density' was parsed, validated and ignored; it is refused, saying where the
// masses come from
TEST(ReliabilityParamFile, DensityIsNotAKey) {
  EXPECT_TRUE(refused(kHead + "material a\n  density 2650\nend\n", 4, "key 'density' is not part of the format"));
  EXPECT_TRUE(refused(kHead + "material a\n  density 2650\nend\n", 4, "the data file (tools/make_sample.py --density)"));
  EXPECT_TRUE(refused(kHead + "material a\n  density 2650\nend\n", 4, "-var rho; delete the line"));
  EXPECT_TRUE(refused(kHead + "material a\n  density 0\nend\n", 4, "key 'density' is not part of the format"));
  EXPECT_TRUE(refused(kHead + "material a\n  E 1\nend\n", 4, "unknown key 'E' in block 'material a': this block takes no keys"));
}

}  // namespace
