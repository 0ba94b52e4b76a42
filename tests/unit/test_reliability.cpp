// Issue 15 "Nothing silent" (docs/input-checks.md): the parameter-file rules it added
// and the randomized parameter-file test.  Label: unit;reliability.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rig/messages.h"
#include "vepd/param_file.h"
#include "vepd/params.h"

#ifndef POTENTIALS_DIR
#error "POTENTIALS_DIR must point to potentials/"
#endif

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

// ---- randomized parameter files --------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// One random mutation of AC10.vepd's lines: a line deleted, duplicated, swapped with
// another, a number replaced by an extreme, NaN, inf or text, a line cut short, or the
// file truncated; 1-3 of them per case.
std::string mutate(std::vector<std::string> lines, std::mt19937_64& rng) {
  static const std::vector<std::string> values = {
      "0", "-0", "-1", "1e308", "-1e308", "1e-308", "4.9e-324", "1e309", "nan", "NaN", "inf", "-inf",
      "abc", "1e", "0x10", "1,5", "", "1 2", "9999999999999999999999", "#", "end", "material", "-", "+"};
  const int n = 1 + (int) (rng() % 3);
  for (int m = 0; m < n && !lines.empty(); m++) {
    const std::size_t i = rng() % lines.size();
    switch (rng() % 7) {
      case 0: lines.erase(lines.begin() + (long) i); break;
      case 1: lines.insert(lines.begin() + (long) i, lines[i]); break;
      case 2: std::swap(lines[i], lines[rng() % lines.size()]); break;
      case 3:
      case 4: {    // a number (or a word) of the line replaced
        std::istringstream in(lines[i]);
        std::vector<std::string> w;
        for (std::string t; in >> t;) w.push_back(t);
        if (w.empty()) break;
        w[rng() % w.size()] = values[rng() % values.size()];
        std::string l = "  ";
        for (const std::string& t : w) l += t + " ";
        lines[i] = l;
        break;
      }
      case 5: lines[i] = lines[i].substr(0, rng() % (lines[i].size() + 1)); break;
      case 6: lines.resize(i); break;
    }
  }
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

bool finite_and_valid(const ParameterSet& s, std::string& why) {
  try {
    for (const auto& ab : s.linear_pairs()) {
      const LinearParams* p = s.linear(ab.first, ab.second);
      if (!p || !std::isfinite(p->E) || !std::isfinite(p->k_ratio) || !std::isfinite(p->mu)) return why = "linear", false;
      validate(*p);
    }
    for (const auto& ab : s.vepd_pairs()) {
      const VepdParams* p = s.vepd(ab.first, ab.second);
      if (!p) return why = "vepd", false;
      for (double v : {p->ve_ratio, p->sigma_max_n, p->sigma_max_s, p->T, p->B, p->E0, p->k_ratio, p->sigma0t, p->C0,
                       p->phi_deg, p->psi_deg, p->uc_n, p->uc_s})
        if (!std::isfinite(v)) return why = "vepd value", false;
      for (const MaxwellArm& a : p->arms)
        if (!std::isfinite(a.E_k) || !std::isfinite(a.E_c)) return why = "arm", false;
      validate(*p);
    }
    for (const Material& m : s.materials())
      if (const LinearParams* w = s.wall(m.name)) validate(*w);
  } catch (const std::exception& e) {
    return why = e.what(), false;
  }
  return true;
}

// 10 000 mutations of potentials/AC10.vepd (a fixed seed): each is accepted with finite,
// valid parameters or refused with a ParameterFileError that names the file and a line;
// never another exception (a crash or a hang would end the test)
TEST(ReliabilityParamFile, TenThousandMutationsOfAC10) {
  std::ifstream in(std::string(POTENTIALS_DIR) + "/AC10.vepd");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::vector<std::string> lines = lines_of(buf.str());
  ASSERT_GT(lines.size(), 50u);
  std::mt19937_64 rng(15);
  int accepted = 0, refused_n = 0;
  for (int k = 0; k < 10000; k++) {
    const std::string text = mutate(lines, rng);
    try {
      const ParameterSet s = parse_parameter_text(text, "mutant.vepd");
      std::string why;
      ASSERT_TRUE(finite_and_valid(s, why)) << "case " << k << " accepted with invalid values (" << why << "):\n"
                                            << text;
      accepted++;
    } catch (const ParameterFileError& e) {
      const std::string msg = e.what();
      ASSERT_EQ(msg.rfind("mutant.vepd", 0), 0u) << "case " << k << ": " << msg;
      ASSERT_EQ(e.path(), "mutant.vepd") << msg;
      // a line (or, with line 0, the whole file: an empty or truncated one)
      if (e.line() > 0) ASSERT_EQ(msg.rfind("mutant.vepd:" + std::to_string(e.line()) + ": ", 0), 0u) << msg;
      refused_n++;
    } catch (const std::exception& e) {
      FAIL() << "case " << k << ": " << typeid(e).name() << ": " << e.what() << "\n" << text;
    } catch (...) {
      FAIL() << "case " << k << ": a non-standard exception\n" << text;
    }
  }
  EXPECT_GT(accepted, 100);    // comments and harmless edits are accepted
  EXPECT_GT(refused_n, 5000);
  std::printf("mutations: %d accepted, %d refused\n", accepted, refused_n);
}

// Item 2: a packing out of proportion to its parameter file.  The bonds: the unbonded
// contacts' largest overlap against the bonds' smallest normal yield displacement (the
// regression sample: 1.46e-5 m against 1.26e-5 m with AC10.vepd, 1.26e-8 m with every
// modulus x 1000); the rig: the largest unbonded force against the load.
TEST(ReliabilityPacking, LockedInOverlapsAgainstTheBonds) {
  EXPECT_EQ(locked_in_warning(1.46e-5, 1e-3, 1.26e-5, "AC10.vepd"), "");
  EXPECT_EQ(locked_in_warning(1.2e-4, 1e-3, 1.26e-5, "AC10.vepd"), "");     // 9.5 x: below 10
  const std::string w = locked_in_warning(1.46e-5, 1e-3, 1.26e-8, "stiff.vepd");
  EXPECT_NE(w.find("1158.73 times the smallest normal yield displacement"), std::string::npos) << w;
  EXPECT_NE(w.find("tools/make_sample.py --max-overlap 1.26e-05"), std::string::npos) << w;
  EXPECT_EQ(locked_in_warning(1.0, 1e-3, 0.0, "no bonds.vepd"), "");          // no intact bond
}

TEST(ReliabilityPacking, LockedInForceAgainstTheLoad) {
  EXPECT_EQ(rig::locked_force_warning(2163.0, 27, 38, 700.0), "");           // AC10 on the regression sample
  const std::string w = rig::locked_force_warning(2.163e6, 27, 38, 700.0);
  EXPECT_EQ(w.rfind("Fix wheel/track: an unbonded contact of the packing (atoms 27 and 38) pushes with 2.163e+06 N/m "
                    "at the start, 3.09e+03 times the wheel's whole load 700 N/m", 0),
            0u)
      << w;
  EXPECT_NE(rig::locked_force_warning(2163.0, 27, 38, 0.001), "");
}

}  // namespace
