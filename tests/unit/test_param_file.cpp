// The contact-parameter file (issue 4): potentials/AC10.vepd against the seed's
// Tables 1-2, valid files, and one test per error (file, line, problem).
#include <gtest/gtest.h>

#include <string>

#include "vepd/param_file.h"

#ifndef PARAM_FILES_DIR
#error "PARAM_FILES_DIR must point to tests/unit/param_files"
#endif
#ifndef POTENTIALS_DIR
#error "POTENTIALS_DIR must point to potentials/"
#endif

using namespace vepd;

namespace {

const std::string kFixtures = PARAM_FILES_DIR;
const std::string kPotentials = POTENTIALS_DIR;

std::string fixture(const std::string& name) { return kFixtures + "/" + name; }

// Expects a ParameterFileError whose what() starts with "<name>:<line>: " (or
// "<name>: " for line 0) and contains every phrase.
template <class F>
void expect_error(F&& f, const std::string& name, int line, std::initializer_list<const char*> phrases) {
  try {
    f();
    ADD_FAILURE() << "no ParameterFileError thrown (expected line " << line << ")";
  } catch (const ParameterFileError& e) {
    const std::string msg = e.what();
    const std::string prefix = line > 0 ? name + ":" + std::to_string(line) + ": " : name + ": ";
    EXPECT_EQ(msg.rfind(prefix, 0), 0u) << "message: " << msg << "\nexpected prefix: " << prefix;
    EXPECT_EQ(e.line(), line) << msg;
    EXPECT_EQ(e.path(), name) << msg;
    for (const char* p : phrases) EXPECT_NE(msg.find(p), std::string::npos) << "no '" << p << "' in: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

void expect_text_error(const std::string& text, int line, std::initializer_list<const char*> phrases) {
  expect_error([&] { parse_parameter_text(text, "case.vepd"); }, "case.vepd", line, phrases);
}

void expect_file_error(const std::string& file, int line, std::initializer_list<const char*> phrases) {
  const std::string path = fixture(file);
  expect_error([&] { read_parameter_file(path); }, path, line, phrases);
}

// Header of every text case: lines 1-2.
const std::string kHead = "asphalt-dem-parameters 1\nunits si\n";
// Lines 3-6: two materials; the next line is 7.
const std::string kMats = kHead + "material a\nend\nmaterial b\nend\n";
const std::string kLinearBody = "  E 1e8\n  k_ratio 2.4\n  mu 0.5\nend\n";

// A valid vepd body (14 key lines + end) after its header line.
std::string vepd_body(const std::string& arm_lines = "  E_km 1e6 2e6\n  E_cm 1e5 1e7\n") {
  return arm_lines +
         "  ve_ratio 2.4\n  sigma_max_n 4e3\n  sigma_max_s 4e3\n  T 0.02\n  B 1.5\n  E0 16e3\n"
         "  k_ratio 2.4\n  sigma0t 100\n  C0 100\n  phi 30\n  psi 10\n  uc_n 1.5e-5\n  uc_s 1.5e-5\nend\n";
}

// ---- AC10 against the seed's tables (values typed in from Tables 1-2) ----------

TEST(ParamFileAC10, EveryValueEqualsTheSeedTables) {
  const ParameterSet s = read_parameter_file(kPotentials + "/AC10.vepd");
  ASSERT_EQ(s.materials().size(), 2u);
  ASSERT_NE(s.material("aggregate"), nullptr);
  ASSERT_NE(s.material("mastic"), nullptr);

  // Table 1: aggregate-aggregate E = 160 MPa, k0n/k0s = 2.4, friction 0.5.
  const LinearParams* aa = s.linear("aggregate", "aggregate");
  ASSERT_NE(aa, nullptr);
  EXPECT_DOUBLE_EQ(aa->E, 160.0e6);
  EXPECT_DOUBLE_EQ(aa->k_ratio, 2.4);
  EXPECT_DOUBLE_EQ(aa->mu, 0.5);
  // Unbonded/broken mastic contacts: the aggregate-aggregate values (vepd-model.md section 1).
  for (const auto& pr : {std::make_pair("mastic", "mastic"), std::make_pair("mastic", "aggregate")}) {
    const LinearParams* l = s.linear(pr.first, pr.second);
    ASSERT_NE(l, nullptr) << pr.first << "-" << pr.second;
    EXPECT_DOUBLE_EQ(l->E, 160.0e6);
    EXPECT_DOUBLE_EQ(l->k_ratio, 2.4);
    EXPECT_DOUBLE_EQ(l->mu, 0.5);
  }
  // Table 1: aggregate/mastic-wall E = 0.4 MPa, 2.4, friction 0.2.
  for (const char* m : {"aggregate", "mastic"}) {
    const LinearParams* w = s.wall(m);
    ASSERT_NE(w, nullptr) << m;
    EXPECT_DOUBLE_EQ(w->E, 0.4e6);
    EXPECT_DOUBLE_EQ(w->k_ratio, 2.4);
    EXPECT_DOUBLE_EQ(w->mu, 0.2);
  }

  // Table 2, columns mastic-mastic / mastic-aggregate.
  struct Column {
    const char* a;
    const char* b;
    double E_km[3];  // MPa
    double E_cm[3];  // MPa*s
    double sigma_max;  // kPa
    double strength;   // sigma0t = C0, kPa
  };
  const Column cols[] = {{"mastic", "mastic", {80.0, 8.0, 0.16}, {0.4, 4.0, 40.0}, 4.05, 0.1},
                         {"mastic", "aggregate", {160.0, 16.0, 0.32}, {0.8, 8.0, 80.0}, 6.08, 0.15}};
  for (const Column& c : cols) {
    SCOPED_TRACE(std::string(c.a) + "-" + c.b);
    const VepdParams* v = s.vepd(c.a, c.b);
    ASSERT_NE(v, nullptr);
    ASSERT_EQ(v->arms.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(v->arms[i].E_k, c.E_km[i] * 1e6) << "E_km^" << i + 1;
      EXPECT_DOUBLE_EQ(v->arms[i].E_c, c.E_cm[i] * 1e6) << "E_cm^" << i + 1;
    }
    EXPECT_DOUBLE_EQ(v->ve_ratio, 2.4);
    EXPECT_DOUBLE_EQ(v->sigma_max_n, c.sigma_max * 1e3);
    EXPECT_DOUBLE_EQ(v->sigma_max_s, c.sigma_max * 1e3);
    EXPECT_DOUBLE_EQ(v->T, 0.02);
    EXPECT_DOUBLE_EQ(v->B, 1.5);
    EXPECT_DOUBLE_EQ(v->E0, 16.0e3);
    EXPECT_DOUBLE_EQ(v->k_ratio, 2.4);
    EXPECT_DOUBLE_EQ(v->sigma0t, c.strength * 1e3);
    EXPECT_DOUBLE_EQ(v->C0, c.strength * 1e3);
    EXPECT_DOUBLE_EQ(v->phi_deg, 30.0);
    EXPECT_DOUBLE_EQ(v->psi_deg, 10.0);
    EXPECT_DOUBLE_EQ(v->uc_n, 0.15e-4);
    EXPECT_DOUBLE_EQ(v->uc_s, 0.15e-4);
    EXPECT_TRUE(v->ve_damage_on());
  }
  // Aggregate-aggregate is not bonded.
  EXPECT_EQ(s.vepd("aggregate", "aggregate"), nullptr);
  EXPECT_EQ(s.vepd_pairs().size(), 2u);
  EXPECT_EQ(s.linear_pairs().size(), 3u);
}

TEST(ParamFileAC10, LookupIsSymmetricAndNamesTheBlockLine) {
  const std::string path = kPotentials + "/AC10.vepd";
  const ParameterSet s = read_parameter_file(path);
  EXPECT_EQ(s.path(), path);
  EXPECT_EQ(s.vepd("mastic", "aggregate"), s.vepd("aggregate", "mastic"));
  EXPECT_EQ(s.linear("mastic", "aggregate"), s.linear("aggregate", "mastic"));
  EXPECT_GT(s.vepd_line("aggregate", "mastic"), 0);
  EXPECT_EQ(s.where_vepd("aggregate", "mastic"), path + ":" + std::to_string(s.vepd_line("mastic", "aggregate")));
  EXPECT_EQ(s.where_vepd("aggregate", "aggregate"), "");
}

// ---- valid files -------------------------------------------------------------

TEST(ParamFileValid, MinimalFile) {
  const ParameterSet s = read_parameter_file(fixture("minimal_valid.vepd"));
  ASSERT_EQ(s.materials().size(), 1u);
  EXPECT_EQ(s.materials()[0].name, "grain");
  EXPECT_EQ(s.materials()[0].line, 5);
  const LinearParams* l = s.linear("grain", "grain");
  ASSERT_NE(l, nullptr);
  EXPECT_EQ(l->E, 1e7);
  EXPECT_EQ(l->k_ratio, 2.0);
  EXPECT_EQ(l->mu, 0.3);
  EXPECT_EQ(s.linear_line("grain", "grain"), 8);
  const LinearParams* w = s.wall("grain");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->E, 2e5);
  EXPECT_EQ(w->k_ratio, 2.5);
  EXPECT_EQ(w->mu, 0.1);
  EXPECT_EQ(s.wall_line("grain"), 14);
  EXPECT_EQ(s.vepd("grain", "grain"), nullptr);
  EXPECT_EQ(s.material("sand"), nullptr);
  EXPECT_EQ(s.linear("grain", "sand"), nullptr);
  EXPECT_EQ(s.wall("sand"), nullptr);
}

TEST(ParamFileValid, SymmetricLookup) {
  const ParameterSet s = parse_parameter_text(kMats + "linear b a\n  E 3e8\n  k_ratio 2\n  mu 0.4\nend\n" +
                                                  "linear a a\n" + kLinearBody + "vepd b a\n" + vepd_body(),
                                              "sym.vepd");
  ASSERT_NE(s.linear("a", "b"), nullptr);
  EXPECT_EQ(s.linear("a", "b"), s.linear("b", "a"));
  EXPECT_EQ(s.linear("a", "b")->E, 3e8);
  EXPECT_NE(s.linear("a", "a"), s.linear("a", "b"));
  EXPECT_EQ(s.linear("b", "b"), nullptr);
  ASSERT_NE(s.vepd("a", "b"), nullptr);
  EXPECT_EQ(s.vepd("a", "b"), s.vepd("b", "a"));
  EXPECT_EQ(s.vepd_line("a", "b"), s.vepd_line("b", "a"));
  EXPECT_EQ(s.vepd("a", "b")->arms.size(), 2u);
  EXPECT_EQ(s.vepd("a", "b")->arms[1].E_c, 1e7);
}

TEST(ParamFileValid, ArmsZero) {
  const ParameterSet s = read_parameter_file(fixture("arms0.vepd"));
  const VepdParams* v = s.vepd("b", "a");
  ASSERT_NE(v, nullptr);
  EXPECT_TRUE(v->arms.empty());
  EXPECT_FALSE(v->ve_damage_on());  // T = 0
  EXPECT_EQ(v->sigma_max_s, 2e3);
  EXPECT_EQ(v->E0, 16e3);
  EXPECT_EQ(s.linear("a", "b")->E, 1e8);
}

TEST(ParamFileValid, ExplicitArmsCountAndNumberForms) {
  const ParameterSet s =
      parse_parameter_text(kMats + "linear a b\n  E +1.6E8\n  k_ratio 2.4\n  mu .5\nend\n" + "vepd a b\n" +
                               vepd_body("  arms 2\n  E_km 1e6 2.\n  E_cm 1e5 1e7\n"),
                           "forms.vepd");
  EXPECT_EQ(s.linear("a", "b")->E, 1.6e8);
  EXPECT_EQ(s.linear("a", "b")->mu, 0.5);
  ASSERT_EQ(s.vepd("a", "b")->arms.size(), 2u);
  EXPECT_EQ(s.vepd("a", "b")->arms[1].E_k, 2.0);
}

TEST(ParamFileValid, CommentsTabsCrlfAndBom) {
  const std::string text =
      "\xEF\xBB\xBF# leading comment\r\n\r\n   # indented comment\r\nasphalt-dem-parameters\t1 # tag\r\n"
      "units si#no space before the comment\r\nmaterial a # c\r\n\t# a comment\t2500\r\nend#c\r\n";
  const ParameterSet s = parse_parameter_text(text, "crlf.vepd");
  ASSERT_NE(s.material("a"), nullptr);
  EXPECT_EQ(s.material("a")->line, 6);
}

// ---- errors: one per problem ----------------------------------------------------

TEST(ParamFileErrors, FileNotFound) {
  const std::string path = fixture("does_not_exist.vepd");
  expect_error([&] { read_parameter_file(path); }, path, 0, {"cannot open", "No such file"});
}

TEST(ParamFileErrors, DirectoryIsNotAFile) {
  expect_error([&] { read_parameter_file(kFixtures); }, kFixtures, 0, {"directory"});
}

TEST(ParamFileErrors, MissingFormatTag) {
  expect_file_error("no_tag.vepd", 2, {"missing format tag", "asphalt-dem-parameters 1"});
}

TEST(ParamFileErrors, EmptyFile) {
  expect_text_error("# only a comment\n\n", 2, {"empty file", "asphalt-dem-parameters 1"});
}

TEST(ParamFileErrors, UnsupportedVersion) {
  expect_text_error("\nasphalt-dem-parameters 2\nunits si\n", 2, {"unsupported format version '2'"});
}

TEST(ParamFileErrors, TagWithoutVersion) {
  expect_text_error("asphalt-dem-parameters\n", 1, {"exactly one version"});
}

TEST(ParamFileErrors, WrongUnits) {
  expect_file_error("bad_units.vepd", 3, {"unsupported units 'real'", "only 'units si'"});
}

TEST(ParamFileErrors, MissingUnitsBeforeBlock) {
  expect_text_error("asphalt-dem-parameters 1\nmaterial a\nend\n", 2, {"missing 'units si'"});
}

TEST(ParamFileErrors, MissingUnitsAtAll) {
  expect_text_error("asphalt-dem-parameters 1\n", 1, {"missing units"});
}

TEST(ParamFileErrors, DuplicateUnits) {
  expect_text_error(kMats + "units si\n", 7, {"duplicate 'units'"});
  expect_text_error("asphalt-dem-parameters 1\n# x\nunits si\nmaterial a\nend\nunits si\n", 6,
                    {"first at line 3"});
}

TEST(ParamFileErrors, UnknownBlockType) {
  expect_text_error(kMats + "linaer a b\n", 7, {"unknown block type 'linaer'", "material, linear, wall, vepd"});
}

TEST(ParamFileErrors, WrongHeaderArity) {
  expect_text_error(kMats + "linear a\n", 7, {"two material names"});
  expect_text_error(kMats + "wall a b\n", 7, {"one material name"});
}

TEST(ParamFileErrors, UnknownKeyListsValidKeys) {
  expect_text_error(kMats + "linear a b\n  E 1e8\n  friction 0.5\n", 9,
                    {"unknown key 'friction'", "valid keys are E, k_ratio, mu"});
}

TEST(ParamFileErrors, MissingKeyAtBlockLine) {
  expect_file_error("missing_key.vepd", 6, {"missing the required key 'mu'", "linear a a"});
}

TEST(ParamFileErrors, MissingVepdKeysAreAllNamed) {
  expect_text_error(kMats + "linear a b\n" + kLinearBody + "vepd a b\n  E_km 1e6\n  E_cm 1e5\nend\n", 12,
                    {"missing the required keys", "'ve_ratio'", "'T'", "'uc_s'"});
}

TEST(ParamFileErrors, DuplicateKey) {
  expect_text_error(kMats + "linear a b\n  E 1e8\n  mu 0.5\n  E 2e8\n", 10,
                    {"duplicate key 'E'", "first given at line 8"});
}

TEST(ParamFileErrors, DuplicateBlockSymmetric) {
  expect_file_error("duplicate_block.vepd", 12, {"duplicate block 'linear b a'", "at line 7"});
}

TEST(ParamFileErrors, DuplicateMaterialAndWall) {
  expect_text_error(kMats + "material a\n", 7, {"duplicate block 'material a'", "line 3"});
  expect_text_error(kMats + "wall a\n" + kLinearBody + "wall a\n", 12, {"duplicate block 'wall a'", "line 7"});
}

TEST(ParamFileErrors, UnknownMaterial) {
  expect_file_error("unknown_material.vepd", 7,
                    {"unknown material 'bitumen'", "declared so far: aggregate, mastic"});
}

TEST(ParamFileErrors, MaterialUsedBeforeDeclaration) {
  expect_text_error(kHead + "material a\nend\nwall b\n" + kLinearBody + "material b\nend\n", 5,
                    {"unknown material 'b'", "declare it first"});
}

TEST(ParamFileErrors, InvalidMaterialName) {
  expect_text_error(kHead + "material NULL\n", 3, {"invalid material name 'NULL'"});
  expect_text_error(kHead + "material 2b\n", 3, {"invalid material name '2b'"});
}

TEST(ParamFileErrors, NonNumberTrailingJunk) {
  expect_file_error("non_number.vepd", 8, {"key 'mu'", "'0.5x' is not a number"});
}

TEST(ParamFileErrors, NonNumberNanInfHexEmptyExponent) {
  for (const char* bad : {"nan", "inf", "-inf", "NaN", "0x10", "1e", "1e+", ".", "-", "1,5", "1e999", "abc"}) {
    SCOPED_TRACE(bad);
    expect_text_error(kMats + "linear a b\n  E 1e8\n  k_ratio " + bad + "\n", 9,
                      {"key 'k_ratio'", (std::string("'") + bad + "' is not a number").c_str()});
  }
}

TEST(ParamFileErrors, NonNumberInList) {
  expect_text_error(kMats + "vepd a b\n  E_km 1e6 2MPa\n", 8, {"key 'E_km'", "'2MPa' is not a number"});
}

TEST(ParamFileErrors, ScalarKeyWithTwoValues) {
  expect_text_error(kMats + "linear a b\n  E 1e8 2e8\n", 8, {"key 'E' takes exactly one value, got 2"});
}

TEST(ParamFileErrors, KeyWithoutValue) {
  expect_text_error(kMats + "linear a b\n  mu\n", 8, {"key 'mu' has no value"});
}

TEST(ParamFileErrors, ArmsNotAnInteger) {
  expect_text_error(kMats + "vepd a b\n  arms 2.5\n", 8, {"'2.5' is not a non-negative integer"});
  expect_text_error(kMats + "vepd a b\n  arms -1\n", 8, {"'-1' is not a non-negative integer"});
}

TEST(ParamFileErrors, EkmEcmCountMismatch) {
  // linear a b (7-11), vepd header (12), E_km (13), E_cm (14).
  expect_text_error(kMats + "linear a b\n" + kLinearBody + "vepd a b\n" +
                        vepd_body("  E_km 1e6 2e6 3e6\n  E_cm 1e5 1e7\n"),
                    14, {"'E_cm' has 2 values but 'E_km' (line 13) has 3"});
}

TEST(ParamFileErrors, ArmsCountMismatch) {
  expect_text_error(kMats + "linear a b\n" + kLinearBody + "vepd a b\n" +
                        vepd_body("  arms 3\n  E_km 1e6 2e6\n  E_cm 1e5 1e7\n"),
                    14, {"'E_km' has 2 values but 'arms 3' (line 13)"});
  expect_text_error(kMats + "linear a b\n" + kLinearBody + "vepd a b\n" +
                        vepd_body("  arms 0\n  E_cm 1e5\n"),
                    14, {"'E_cm' has 1 values but 'arms 0' (line 13)", "leave out E_km and E_cm"});
}

TEST(ParamFileErrors, MissingEndAtEof) {
  expect_file_error("missing_end.vepd", 5, {"block 'wall a' is not closed", "add a line 'end'"});
}

TEST(ParamFileErrors, BlockInsideBlockMeansMissingEnd) {
  expect_text_error(kMats + "linear a b\n  E 1e8\nlinear a a\n", 9,
                    {"'linear' inside block 'linear a b'", "opened at line 7", "'end' first"});
}

TEST(ParamFileErrors, TokensAfterEnd) {
  expect_text_error(kHead + "material a\nend material\n", 4, {"unexpected tokens after 'end': 'material'"});
}

TEST(ParamFileErrors, EndWithoutBlock) {
  expect_text_error(kMats + "end\n", 7, {"'end' without an open block"});
}

TEST(ParamFileErrors, VepdWithoutLinearBlock) {
  expect_text_error(kMats + "linear a a\n" + kLinearBody + "vepd b a\n" + vepd_body(), 12,
                    {"has no matching linear block", "linear a b"});
}

TEST(ParamFileErrors, InvalidLinearPhysicsAtBlockLine) {
  expect_text_error(kMats + "linear a b\n  E -1e8\n  k_ratio 2.4\n  mu 0.5\nend\n", 7,
                    {"invalid parameters in block 'linear a b'", "E = -1e+08 Pa must be finite and > 0"});
  expect_text_error(kMats + "wall b\n  E 1e8\n  k_ratio 2.4\n  mu -0.1\nend\n", 7,
                    {"invalid parameters in block 'wall b'", "mu = -0.1"});
}

TEST(ParamFileErrors, InvalidVepdPhysicsAtBlockLine) {
  // psi > phi; the message uses the file's key names.
  std::string body = vepd_body();
  body.replace(body.find("psi 10"), 6, "psi 40");
  expect_text_error(kMats + "linear a b\n" + kLinearBody + "vepd a b\n" + body, 12,
                    {"invalid parameters in block 'vepd a b'", "psi = 40", "phi = 30"});
}

}  // namespace
