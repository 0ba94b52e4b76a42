// One test per rejected parameter rule (issue 3), plus the accepted edge cases.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "helpers.h"

using namespace vepd;

namespace {

struct VepdRule {
  const char* name;
  std::function<void(VepdParams&)> mutate;
  const char* must_mention;  // parameter named in what()
};

void PrintTo(const VepdRule& r, std::ostream* os) { *os << r.name; }

class VepdRejects : public ::testing::TestWithParam<VepdRule> {};

TEST_P(VepdRejects, ConstructionThrowsNamingTheParameter) {
  VepdParams p = vt::table2_mm();
  ASSERT_NO_THROW(BondLaw(p, 2, 1e-6));  // the base set is valid
  GetParam().mutate(p);
  try {
    BondLaw law(p, 2, 1e-6);
    FAIL() << "accepted an ill-posed set: " << GetParam().name;
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().must_mention), std::string::npos) << e.what();
    const std::invalid_argument& base = e;  // derived from std::invalid_argument
    (void)base;
  }
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    Rules, VepdRejects,
    ::testing::Values(
        VepdRule{"ArmEkZero", [](VepdParams& p) { p.arms[1].E_k = 0.0; }, "arms[1].E_k"},
        VepdRule{"ArmEkNegative", [](VepdParams& p) { p.arms[0].E_k = -1.0; }, "arms[0].E_k"},
        VepdRule{"ArmEcZero", [](VepdParams& p) { p.arms[2].E_c = 0.0; }, "arms[2].E_c"},
        VepdRule{"ArmEcNaN", [](VepdParams& p) { p.arms[2].E_c = kNaN; }, "arms[2].E_c"},
        VepdRule{"VeRatioZero", [](VepdParams& p) { p.ve_ratio = 0.0; }, "ve_ratio"},
        VepdRule{"E0Zero", [](VepdParams& p) { p.E0 = 0.0; }, "E0"},
        VepdRule{"E0Negative", [](VepdParams& p) { p.E0 = -16e3; }, "E0"},
        VepdRule{"KRatioZero", [](VepdParams& p) { p.k_ratio = 0.0; }, "k_ratio"},
        VepdRule{"Sigma0tZero", [](VepdParams& p) { p.sigma0t = 0.0; }, "sigma0t"},
        VepdRule{"PhiZero", [](VepdParams& p) { p.phi_deg = 0.0; p.psi_deg = 0.0; }, "phi_deg"},
        VepdRule{"PhiNinety", [](VepdParams& p) { p.phi_deg = 90.0; }, "phi_deg"},
        VepdRule{"PhiNegative", [](VepdParams& p) { p.phi_deg = -5.0; p.psi_deg = 0.0; }, "phi_deg"},
        VepdRule{"PsiNegative", [](VepdParams& p) { p.psi_deg = -1.0; }, "psi_deg"},
        VepdRule{"PsiNinety", [](VepdParams& p) { p.phi_deg = 89.0; p.psi_deg = 90.0; }, "psi_deg"},
        VepdRule{"PsiAbovePhi", [](VepdParams& p) { p.psi_deg = 31.0; }, "psi_deg"},
        VepdRule{"C0EqualsSigma0tTanPhi",
                 [](VepdParams& p) { p.C0 = p.sigma0t * std::tan(vt::deg(p.phi_deg)); }, "C0"},
        VepdRule{"C0BelowSigma0tTanPhi", [](VepdParams& p) { p.phi_deg = 60.0; p.C0 = 150.0; }, "C0"},
        VepdRule{"UcnZero", [](VepdParams& p) { p.uc_n = 0.0; }, "uc_n"},
        VepdRule{"UcsNegative", [](VepdParams& p) { p.uc_s = -1e-5; }, "uc_s"},
        VepdRule{"TNegative", [](VepdParams& p) { p.T = -0.02; }, "T ="},
        VepdRule{"SigmaMaxNZeroWithDamage", [](VepdParams& p) { p.sigma_max_n = 0.0; }, "sigma_max_n"},
        VepdRule{"SigmaMaxSZeroWithDamage", [](VepdParams& p) { p.sigma_max_s = -1.0; }, "sigma_max_s"},
        VepdRule{"BZeroWithDamage", [](VepdParams& p) { p.B = 0.0; }, "B ="},
        VepdRule{"BreakEpsZero", [](VepdParams& p) { p.break_eps = 0.0; }, "break_eps"},
        VepdRule{"BreakEpsOne", [](VepdParams& p) { p.break_eps = 1.0; }, "break_eps"},
        VepdRule{"BreakDistanceZero", [](VepdParams& p) { p.break_distance = 0.0; }, "break_distance"},
        VepdRule{"EpRtolZero", [](VepdParams& p) { p.ep_rtol = 0.0; }, "ep_rtol"},
        VepdRule{"EpRtolTooLarge", [](VepdParams& p) { p.ep_rtol = 1e-3; }, "ep_rtol"},
        VepdRule{"EpRtolNaN", [](VepdParams& p) { p.ep_rtol = kNaN; }, "ep_rtol"},
        VepdRule{"EpMaxIterBelowTen", [](VepdParams& p) { p.ep_max_iter = 9; }, "ep_max_iter"},
        VepdRule{"EpMaxDepthNegative", [](VepdParams& p) { p.ep_max_depth = -1; }, "ep_max_depth"},
        VepdRule{"EpMaxDepthAboveThirty", [](VepdParams& p) { p.ep_max_depth = 31; }, "ep_max_depth"}),
    [](const ::testing::TestParamInfo<VepdRule>& i) { return std::string(i.param.name); });

TEST(VepdRejects, C0MessageExplainsEq15) {
  VepdParams p = vt::table2_mm();
  p.C0 = 1e-4;
  try {
    BondLaw law(p, 3, 1e-6);
    FAIL();
  } catch (const ParameterError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("sigma0t*tan(phi)"), std::string::npos) << w;
    EXPECT_NE(w.find("Eq. 15"), std::string::npos) << w;
  }
}

TEST(VepdRejects, BadDimensionAndTimestep) {
  const VepdParams p = vt::table2_mm();
  EXPECT_THROW(BondLaw(p, 1, 1e-6), ParameterError);
  EXPECT_THROW(BondLaw(p, 2, 0.0), ParameterError);
  EXPECT_THROW(BondLaw(p, 2, -1e-6), ParameterError);
  BondLaw b(p, 2, 1e-6);
  EXPECT_THROW(b.set_timestep(std::numeric_limits<double>::infinity()), ParameterError);
  EXPECT_DOUBLE_EQ(b.timestep(), 1e-6);  // unchanged after the rejected call
}

TEST(VepdAccepts, ThresholdsMayBeZeroWhenVeDamageIsOff) {
  VepdParams p = vt::table2_mm();
  p.sigma_max_n = p.sigma_max_s = 0.0;
  p.B = 0.0;
  p.T = 0.0;  // off by T = 0
  EXPECT_NO_THROW(BondLaw(p, 2, 1e-6));
  p.T = 0.02;
  p.ve_damage = false;  // forced off
  BondLaw b(p, 2, 1e-6);
  EXPECT_FALSE(b.ve_damage_on());
  EXPECT_EQ(b.layout().dve, -1);
}

TEST(VepdAccepts, ReturnMappingControlsAtTheirLimits) {
  VepdParams p = vt::table2_mm();
  p.ep_rtol = 0.99e-3;
  p.ep_max_iter = 10;
  p.ep_max_depth = 0;
  EXPECT_NO_THROW(BondLaw(p, 2, 1e-6));
  p.ep_rtol = 1e-300;
  p.ep_max_depth = 30;
  EXPECT_NO_THROW(BondLaw(p, 3, 1e-6));
}

TEST(VepdAccepts, EdgeAnglesAndZeroArms) {
  VepdParams p = vt::table2_mm();
  p.psi_deg = 0.0;
  EXPECT_NO_THROW(BondLaw(p, 3, 1e-6));
  p.psi_deg = p.phi_deg;  // psi == phi allowed (associated flow in the normal direction)
  EXPECT_NO_THROW(BondLaw(p, 3, 1e-6));
  p.arms.clear();
  p.ve_ratio = 0.0;  // irrelevant without arms
  EXPECT_NO_THROW(BondLaw(p, 3, 1e-6));
}

// ---- softening displacement vs yield displacement (depends on L) -------------
TEST(SofteningRule, RejectsUcnBelowNormalYieldDisplacement) {
  const VepdParams p = vt::table2_mm();
  // sigma0t L / E0 = 100 * L / 16e3 ; uc_n = 1.5e-5 -> L_max = 2.4 mm
  EXPECT_NO_THROW(require_softening(p, 2.2e-3));
  try {
    require_softening(p, 3.0e-3);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("uc_n"), std::string::npos) << e.what();
  }
  const SofteningCheck c = check_softening(p, 3.0e-3);
  EXPECT_FALSE(c.ok_n);
  EXPECT_NEAR(c.yield_disp_n, 100.0 * 3.0e-3 / 16e3, 1e-18);
  EXPECT_NEAR(c.L_max_n, 1.5e-5 * 16e3 / 100.0, 1e-15);
}

TEST(SofteningRule, ShearVersionIsReportedAndOptionallyEnforced) {
  const VepdParams p = vt::table2_mm();
  // C0 k_ratio L / E0 at L = 2 mm = 3.0e-5 m > uc_s = 1.5e-5 m: the seed's own set.
  const SofteningCheck c = check_softening(p, 2.0e-3);
  EXPECT_TRUE(c.ok_n);
  EXPECT_FALSE(c.ok_s);
  EXPECT_NEAR(c.yield_disp_s, 3.0e-5, 1e-18);
  EXPECT_NO_THROW(require_softening(p, 2.0e-3));
  EXPECT_THROW(require_softening(p, 2.0e-3, /*shear_too=*/true), ParameterError);
  EXPECT_THROW(require_softening(p, 0.0), ParameterError);
}

TEST(SofteningRule, SeedMasticAggregateSetViolatesItForEveryPossibleL) {
  VepdParams p = vt::table2_mm();  // mastic-aggregate: sigma0t = C0 = 0.15 kPa
  p.sigma0t = p.C0 = 150.0;
  // L >= R_mastic + R_aggregate >= 1.0 mm + 1.1 mm; L_max = uc E0 / sigma0t = 1.6 mm.
  EXPECT_LT(check_softening(p, 1.0).L_max_n, 2.1e-3);
  EXPECT_THROW(require_softening(p, 2.1e-3), ParameterError);
}

// ---- linear law ----------------------------------------------------------------
struct LinRule {
  const char* name;
  std::function<void(LinearParams&)> mutate;
  const char* must_mention;
};
void PrintTo(const LinRule& r, std::ostream* os) { *os << r.name; }
class LinearRejects : public ::testing::TestWithParam<LinRule> {};
TEST_P(LinearRejects, ConstructionThrows) {
  LinearParams p{160e6, 2.4, 0.5};
  ASSERT_NO_THROW(LinearLaw{p});
  GetParam().mutate(p);
  try {
    LinearLaw law(p);
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().must_mention), std::string::npos) << e.what();
  }
}
INSTANTIATE_TEST_SUITE_P(Rules, LinearRejects,
                         ::testing::Values(LinRule{"EZero", [](LinearParams& p) { p.E = 0.0; }, "E ="},
                                           LinRule{"ENaN", [](LinearParams& p) { p.E = kNaN; }, "E ="},
                                           LinRule{"KRatioNegative", [](LinearParams& p) { p.k_ratio = -2.4; },
                                                   "k_ratio"},
                                           LinRule{"MuNegative", [](LinearParams& p) { p.mu = -0.1; }, "mu"}),
                         [](const ::testing::TestParamInfo<LinRule>& i) { return std::string(i.param.name); });

TEST(LinearAccepts, ZeroFriction) { EXPECT_NO_THROW(LinearLaw(LinearParams{0.4e6, 2.4, 0.0})); }

// ---- geometry helpers (Eqs. 21-22) -------------------------------------------------
TEST(Geometry, LengthAndArea) {
  EXPECT_DOUBLE_EQ(contact_length(1e-3, 1.1e-3), 2.1e-3);
  EXPECT_DOUBLE_EQ(contact_length_wall(1e-3), 1e-3);
  EXPECT_DOUBLE_EQ(contact_area_2d(1e-3), 2e-3);
  EXPECT_DOUBLE_EQ(contact_area_2d(1e-3, 0.05), 1e-4);
  EXPECT_NEAR(contact_area_3d(1e-3), 3.14159265358979e-6, 1e-18);
}

TEST(Layout, SizeDependsOnWhatTheCategoryUses) {
  VepdParams p = vt::table2_mm();
  // 2D: 8 scalars + e_s(1) + D_ve + 3 arms * 2 + lin(1) = 17
  EXPECT_EQ(BondLaw::state_size(p, 2), 8 + 1 + 1 + 3 * 2 + 1);
  EXPECT_EQ(BondLaw::state_size(p, 3), 8 + 3 + 1 + 3 * 4 + 3);
  p.T = 0.0;
  EXPECT_EQ(BondLaw::state_size(p, 2), 8 + 1 + 3 * 2 + 1);
  p.arms.resize(6, MaxwellArm{1e6, 1e6});  // runtime-N path
  BondLaw b(p, 3, 1e-6);
  EXPECT_EQ(b.state_size(), 8 + 3 + 6 * 4 + 3);
  EXPECT_EQ(b.linear_offset(), b.state_size() - 3);
}

}  // namespace
