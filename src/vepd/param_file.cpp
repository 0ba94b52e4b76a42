// vepd/param_file.cpp -- reader of the contact-parameter files (format: potentials/README.md).
#include "vepd/param_file.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace vepd {

ParameterFileError::ParameterFileError(const std::string& path, int line, const std::string& problem)
    : std::runtime_error(line > 0 ? path + ":" + std::to_string(line) + ": " + problem
                                  : path + ": " + problem),
      path_(path),
      line_(line),
      problem_(problem) {}

// ---- lookup ------------------------------------------------------------------

const Material* ParameterSet::material(const std::string& name) const {
  for (const Material& m : materials_)
    if (m.name == name) return &m;
  return nullptr;
}

const LinearParams* ParameterSet::linear(const std::string& a, const std::string& b) const {
  auto it = linear_.find(key(a, b));
  return it == linear_.end() ? nullptr : &it->second.params;
}

const VepdParams* ParameterSet::vepd(const std::string& a, const std::string& b) const {
  auto it = vepd_.find(key(a, b));
  return it == vepd_.end() ? nullptr : &it->second.params;
}

const LinearParams* ParameterSet::wall(const std::string& a) const {
  auto it = wall_.find(a);
  return it == wall_.end() ? nullptr : &it->second.params;
}

int ParameterSet::linear_line(const std::string& a, const std::string& b) const {
  auto it = linear_.find(key(a, b));
  return it == linear_.end() ? 0 : it->second.line;
}

int ParameterSet::vepd_line(const std::string& a, const std::string& b) const {
  auto it = vepd_.find(key(a, b));
  return it == vepd_.end() ? 0 : it->second.line;
}

int ParameterSet::wall_line(const std::string& a) const {
  auto it = wall_.find(a);
  return it == wall_.end() ? 0 : it->second.line;
}

namespace {
std::string where(const std::string& path, int line) {
  return line > 0 ? path + ":" + std::to_string(line) : std::string();
}
}  // namespace

std::string ParameterSet::where_linear(const std::string& a, const std::string& b) const {
  return where(path_, linear_line(a, b));
}
std::string ParameterSet::where_vepd(const std::string& a, const std::string& b) const {
  return where(path_, vepd_line(a, b));
}
std::string ParameterSet::where_wall(const std::string& a) const { return where(path_, wall_line(a)); }

std::vector<ParameterSet::Pair> ParameterSet::linear_pairs() const {
  std::vector<Pair> v;
  for (const auto& kv : linear_) v.push_back(kv.first);
  return v;
}

std::vector<ParameterSet::Pair> ParameterSet::vepd_pairs() const {
  std::vector<Pair> v;
  for (const auto& kv : vepd_) v.push_back(kv.first);
  return v;
}

// ---- parser --------------------------------------------------------------------

namespace {

const char* const kTag = "asphalt-dem-parameters";
const char* const kVersion = "1";

enum class Kind { Material, Linear, Wall, Vepd };
enum class Arity { Scalar, List, Count };

struct KeySpec {
  const char* name;
  Arity arity;
  const char* what;  // meaning and unit, for messages
};

const std::vector<KeySpec>& specs(Kind k) {
  // (no keys: 'density' was parsed and ignored until issue 15; it is refused, see below)
  static const std::vector<KeySpec> material = {};
  static const std::vector<KeySpec> linear = {
      {"E", Arity::Scalar, "effective modulus [Pa], k_n = E/L (Eq. 22)"},
      {"k_ratio", Arity::Scalar, "k_n/k_s (Eq. 23)"},
      {"mu", Arity::Scalar, "Coulomb friction coefficient"}};
  static const std::vector<KeySpec> vepd = {
      {"arms", Arity::Count, "number of Maxwell arms, optional"},
      {"E_km", Arity::List, "Maxwell spring moduli [Pa], one per arm (Table 2)"},
      {"E_cm", Arity::List, "Maxwell dashpot moduli [Pa*s], one per arm (Table 2)"},
      {"ve_ratio", Arity::Scalar, "K^n/K^s = C^n/C^s of the arms (Table 2)"},
      {"sigma_max_n", Arity::Scalar, "VE damage tensile threshold [Pa] (Eq. 11)"},
      {"sigma_max_s", Arity::Scalar, "VE damage shear threshold [Pa] (Eq. 11)"},
      {"T", Arity::Scalar, "VE damage parameter T [1/s] (Eq. 11; 0 = no VE damage)"},
      {"B", Arity::Scalar, "VE damage exponent B (Eq. 11)"},
      {"E0", Arity::Scalar, "elastoplastic effective modulus E_f^0 [Pa], k0n = E0/L (Eq. 12)"},
      {"k_ratio", Arity::Scalar, "k0n/k0s (Eq. 13)"},
      {"sigma0t", Arity::Scalar, "tensile strength [Pa] (Eq. 14)"},
      {"C0", Arity::Scalar, "cohesion [Pa] (Eq. 14)"},
      {"phi", Arity::Scalar, "friction angle [degrees] (Eq. 14)"},
      {"psi", Arity::Scalar, "dilatancy angle [degrees] (Eq. 17)"},
      {"uc_n", Arity::Scalar, "normal softening displacement [m] (Eq. 18)"},
      {"uc_s", Arity::Scalar, "shear softening displacement [m] (Eq. 18)"}};
  switch (k) {
    case Kind::Material: return material;
    case Kind::Linear:
    case Kind::Wall: return linear;
    case Kind::Vepd: return vepd;
  }
  return linear;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Material: return "material";
    case Kind::Linear: return "linear";
    case Kind::Wall: return "wall";
    case Kind::Vepd: return "vepd";
  }
  return "?";
}

bool block_kind(const std::string& s, Kind& k) {
  if (s == "material") k = Kind::Material;
  else if (s == "linear") k = Kind::Linear;
  else if (s == "wall") k = Kind::Wall;
  else if (s == "vepd") k = Kind::Vepd;
  else return false;
  return true;
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

// A finite decimal number: [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
// The whole token must match (no "1.5x", no hex, no nan/inf).
bool parse_number(const std::string& tok, double& out) {
  std::size_t i = 0;
  const std::size_t n = tok.size();
  auto digits = [&]() {
    std::size_t s = i;
    while (i < n && tok[i] >= '0' && tok[i] <= '9') ++i;
    return i - s;
  };
  if (i < n && (tok[i] == '+' || tok[i] == '-')) ++i;
  std::size_t mant = digits();
  if (i < n && tok[i] == '.') {
    ++i;
    mant += digits();
  }
  if (mant == 0) return false;
  if (i < n && (tok[i] == 'e' || tok[i] == 'E')) {
    ++i;
    if (i < n && (tok[i] == '+' || tok[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  if (i != n) return false;
  const char* first = tok.data() + (tok[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, tok.data() + n, out, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != tok.data() + n) return false;
  return std::isfinite(out);
}

bool parse_count(const std::string& tok, int& out) {
  if (tok.empty() || tok.size() > 6) return false;
  for (char c : tok)
    if (c < '0' || c > '9') return false;
  out = std::stoi(tok);
  return true;
}

bool valid_name(const std::string& s) {
  if (s.empty() || s == "NULL") return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!(alpha(c) || (c >= '0' && c <= '9') || c == '-' || c == '.')) return false;
  return true;
}

struct Value {
  std::vector<double> numbers;
  int count = 0;  // for Arity::Count
  int line = 0;
};

struct Block {
  Kind kind = Kind::Material;
  std::vector<std::string> names;
  int line = 0;
  std::map<std::string, Value> keys;

  std::string label() const { return quote(std::string(kind_name(kind)) + " " + join(names, " ")); }
  const Value* get(const std::string& k) const {
    auto it = keys.find(k);
    return it == keys.end() ? nullptr : &it->second;
  }
  double scalar(const std::string& k) const { return keys.at(k).numbers.at(0); }
};

std::vector<std::string> tokenize(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == '#') break;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
      if (!cur.empty()) out.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// Parameter names of vepd::validate -> the keys of the file.
std::string file_names(std::string msg) {
  const std::pair<const char*, const char*> repl[] = {{"phi_deg", "phi"}, {"psi_deg", "psi"}};
  for (const auto& r : repl) {
    const std::string from = r.first, to = r.second;
    for (std::size_t p = msg.find(from); p != std::string::npos; p = msg.find(from, p + to.size()))
      msg.replace(p, from.size(), to);
  }
  return msg;
}

}  // namespace

class ParameterFileParser {
 public:
  explicit ParameterFileParser(const std::string& name) { set_.path_ = name; }

  ParameterSet parse(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    int lineno = 0;
    while (std::getline(in, raw)) {
      ++lineno;
      if (lineno == 1 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0) raw.erase(0, 3);  // UTF-8 BOM
      const std::vector<std::string> tok = tokenize(raw);
      if (tok.empty()) continue;
      line_ = lineno;
      if (!have_tag_) {
        tag_line(tok);
      } else if (open_) {
        in_block(tok);
      } else {
        top_level(tok);
      }
    }
    const int last = lineno > 0 ? lineno : 1;
    if (!have_tag_)
      fail(last, std::string("empty file: the first non-comment line must be the format tag '") + kTag + " " +
                     kVersion + "'");
    if (open_)
      fail(block_.line, "block " + block_.label() +
                            " is not closed: add a line 'end' after its last key (reached the end of the file)");
    if (units_line_ == 0)
      fail(tag_line_, "missing units line: add 'units si' after the format tag");
    for (const auto& kv : set_.vepd_)
      if (set_.linear_.find(kv.first) == set_.linear_.end())
        fail(kv.second.line, "vepd block for the pair " + kv.first.first + "-" + kv.first.second +
                                 " has no matching linear block: add 'linear " + kv.first.first + " " +
                                 kv.first.second +
                                 " ... end' (the law of unbonded or broken contacts, vepd-model.md section 1)");
    return std::move(set_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const {
    throw ParameterFileError(set_.path_, line, problem);
  }
  [[noreturn]] void fail(const std::string& problem) const { fail(line_, problem); }

  void tag_line(const std::vector<std::string>& tok) {
    const std::string want = std::string(kTag) + " " + kVersion;
    if (tok[0] != kTag)
      fail("missing format tag: the first non-comment line must be '" + want + "', found " +
           quote(join(tok, " ")));
    if (tok.size() != 2)
      fail("the format tag takes exactly one version number: write '" + want + "'");
    if (tok[1] != kVersion)
      fail("unsupported format version " + quote(tok[1]) + ": this reader knows version " + kVersion +
           " only; write '" + want + "'");
    have_tag_ = true;
    tag_line_ = line_;
  }

  void top_level(const std::vector<std::string>& tok) {
    const std::string& w = tok[0];
    if (w == "units") {
      if (units_line_ > 0)
        fail("duplicate 'units' line (first at line " + std::to_string(units_line_) + "): keep one");
      if (tok.size() != 2) fail("'units' takes exactly one value: write 'units si'");
      if (tok[1] != "si")
        fail("unsupported units " + quote(tok[1]) +
             ": only 'units si' is supported (Pa, Pa*s, m, kg/m^3, 1/s); convert the values to SI");
      units_line_ = line_;
      return;
    }
    if (w == kTag) fail("the format tag may appear only once, as the first non-comment line");
    if (w == "end") fail("'end' without an open block: remove it or open a block before it");
    Kind k;
    if (!block_kind(w, k))
      fail("unknown block type " + quote(w) + ": expected one of material, linear, wall, vepd");
    if (units_line_ == 0) fail("missing 'units si' before the first block: add the line 'units si' after the format tag");
    open_block(k, tok);
  }

  void open_block(Kind k, const std::vector<std::string>& tok) {
    const std::size_t want = (k == Kind::Linear || k == Kind::Vepd) ? 2 : 1;
    const std::string kn = kind_name(k);
    if (tok.size() - 1 != want) {
      const std::string form = want == 2 ? kn + " <material> <material>" : kn + " <material>";
      fail("a " + kn + " block header takes " + (want == 2 ? "two material names" : "one material name") +
           ", got " + std::to_string(tok.size() - 1) + ": write '" + form + "'");
    }
    block_ = Block();
    block_.kind = k;
    block_.line = line_;
    block_.names.assign(tok.begin() + 1, tok.end());

    if (k == Kind::Material) {
      const std::string& name = block_.names[0];
      if (!valid_name(name))
        fail("invalid material name " + quote(name) +
             ": use a letter or '_' first, then letters, digits, '_', '-' or '.' (not NULL)");
      if (const Material* m = set_.material(name))
        fail("duplicate block 'material " + name + "': already declared at line " + std::to_string(m->line) +
             "; keep one");
    } else {
      for (const std::string& name : block_.names)
        if (!set_.material(name)) {
          std::vector<std::string> known;
          for (const Material& m : set_.materials_) known.push_back(m.name);
          fail("unknown material " + quote(name) + " in " + block_.label() +
               ": declare it first with a 'material " + name + " ... end' block (declared so far: " +
               (known.empty() ? std::string("none") : join(known, ", ")) + ")");
        }
      int prev = 0;
      if (k == Kind::Linear) prev = set_.linear_line(block_.names[0], block_.names[1]);
      if (k == Kind::Vepd) prev = set_.vepd_line(block_.names[0], block_.names[1]);
      if (k == Kind::Wall) prev = set_.wall_line(block_.names[0]);
      if (prev > 0)
        fail("duplicate block " + block_.label() + ": this " +
             (k == Kind::Wall ? "material already has a wall block"
                              : "material pair already has a " + kn + " block (pair order does not matter)") +
             " at line " + std::to_string(prev) + "; keep one");
    }
    open_ = true;
  }

  void in_block(const std::vector<std::string>& tok) {
    const std::string& w = tok[0];
    if (w == "end") {
      if (tok.size() > 1)
        fail("unexpected tokens after 'end': " + quote(join(std::vector<std::string>(tok.begin() + 1, tok.end()), " ")) +
             " (nothing may follow 'end' on its line except a # comment)");
      close_block();
      return;
    }
    Kind other;
    if (block_kind(w, other) || w == "units" || w == kTag)
      fail(quote(w) + " inside block " + block_.label() + " (opened at line " + std::to_string(block_.line) +
           "): close that block with 'end' first");
    const std::vector<KeySpec>& sp = specs(block_.kind);
    const KeySpec* spec = nullptr;
    for (const KeySpec& s : sp)
      if (w == s.name) spec = &s;
    if (!spec && block_.kind == Kind::Material && w == "density")
      fail("key 'density' is not part of the format (it was never used): the particle masses come from "
           "the data file (tools/make_sample.py --density) and, with density scaling, the decks' -var rho; "
           "delete the line (potentials/README.md)");
    if (!spec && sp.empty())
      fail("unknown key " + quote(w) + " in block " + block_.label() + ": this block takes no keys");
    if (!spec) {
      std::vector<std::string> valid;
      for (const KeySpec& s : sp) valid.push_back(s.name);
      fail("unknown key " + quote(w) + " in block " + block_.label() +
           ": valid keys are " + join(valid, ", "));
    }
    if (const Value* v = block_.get(w))
      fail("duplicate key " + quote(w) + " in block " + block_.label() + " (first given at line " +
           std::to_string(v->line) + "): keep one");
    const std::size_t nval = tok.size() - 1;
    Value val;
    val.line = line_;
    if (nval == 0)
      fail("key " + quote(w) + " has no value: write '" + w + " <value>' (" + spec->what + ")");
    if (spec->arity != Arity::List && nval != 1)
      fail("key " + quote(w) + " takes exactly one value, got " + std::to_string(nval) + " (" + spec->what + ")");
    if (spec->arity == Arity::Count) {
      if (!parse_count(tok[1], val.count))
        fail("key " + quote(w) + ": " + quote(tok[1]) +
             " is not a non-negative integer (the number of Maxwell arms)");
    } else {
      for (std::size_t i = 1; i < tok.size(); ++i) {
        double x = 0.0;
        if (!parse_number(tok[i], x))
          fail("key " + quote(w) + ": " + quote(tok[i]) +
               " is not a number (write a finite decimal number such as 1.5 or 160e6; no units suffix, "
               "nan or inf)");
        val.numbers.push_back(x);
      }
    }
    block_.keys[w] = val;
  }

  void require(const std::vector<std::string>& keys) const {
    std::vector<std::string> missing;
    for (const std::string& k : keys)
      if (!block_.get(k)) missing.push_back(quote(k));
    if (missing.empty()) return;
    std::string what;
    for (const KeySpec& s : specs(block_.kind))
      for (const std::string& k : keys)
        if (k == s.name && !block_.get(k)) what += std::string(what.empty() ? "" : "; ") + s.name + ": " + s.what;
    const bool many = missing.size() > 1;
    if (missing.size() > 3) what = "see potentials/README.md for their meaning and units";
    fail(block_.line, "block " + block_.label() + " is missing the required key" + (many ? "s " : " ") +
                          join(missing, ", ") + " (" + what + "); add " + (many ? "them" : "it") +
                          " before 'end'");
  }

  template <class P, class F>
  void checked(const P& p, F&& validate_fn) const {
    try {
      validate_fn(p);
    } catch (const ParameterError& e) {
      fail(block_.line, "invalid parameters in block " + block_.label() + ": " + file_names(e.what()));
    }
  }

  LinearParams linear_params() const {
    require({"E", "k_ratio", "mu"});
    LinearParams p;
    p.E = block_.scalar("E");
    p.k_ratio = block_.scalar("k_ratio");
    p.mu = block_.scalar("mu");
    checked(p, [](const LinearParams& q) { validate(q); });
    return p;
  }

  VepdParams vepd_params() const {
    const Value* arms = block_.get("arms");
    const Value* ek = block_.get("E_km");
    const Value* ec = block_.get("E_cm");
    const bool no_arms = arms && arms->count == 0;
    std::vector<std::string> req = {"sigma_max_n", "sigma_max_s", "T",  "B",   "E0",   "k_ratio",
                                    "sigma0t",     "C0",          "phi", "psi", "uc_n", "uc_s"};
    if (!no_arms) req.insert(req.begin(), {"E_km", "E_cm", "ve_ratio"});
    require(req);
    if (arms) {
      for (const auto& kv : {std::make_pair("E_km", ek), std::make_pair("E_cm", ec)})
        if (kv.second && static_cast<int>(kv.second->numbers.size()) != arms->count)
          fail(kv.second->line, std::string("key '") + kv.first + "' has " +
                                    std::to_string(kv.second->numbers.size()) + " values but 'arms " +
                                    std::to_string(arms->count) + "' (line " + std::to_string(arms->line) +
                                    ") states " + std::to_string(arms->count) +
                                    " Maxwell arms: give one value per arm" +
                                    (arms->count == 0 ? " (with arms 0, leave out E_km and E_cm)" : ""));
    } else if (ek->numbers.size() != ec->numbers.size()) {
      fail(ec->line, "key 'E_cm' has " + std::to_string(ec->numbers.size()) + " values but 'E_km' (line " +
                         std::to_string(ek->line) + ") has " + std::to_string(ek->numbers.size()) +
                         ": give one E_km and one E_cm value per Maxwell arm");
    }
    VepdParams p;
    if (ek)
      for (std::size_t i = 0; i < ek->numbers.size(); ++i) p.arms.push_back({ek->numbers[i], ec->numbers[i]});
    if (block_.get("ve_ratio")) p.ve_ratio = block_.scalar("ve_ratio");
    p.sigma_max_n = block_.scalar("sigma_max_n");
    p.sigma_max_s = block_.scalar("sigma_max_s");
    p.T = block_.scalar("T");
    p.B = block_.scalar("B");
    p.E0 = block_.scalar("E0");
    p.k_ratio = block_.scalar("k_ratio");
    p.sigma0t = block_.scalar("sigma0t");
    p.C0 = block_.scalar("C0");
    p.phi_deg = block_.scalar("phi");
    p.psi_deg = block_.scalar("psi");
    p.uc_n = block_.scalar("uc_n");
    p.uc_s = block_.scalar("uc_s");
    checked(p, [](const VepdParams& q) { validate(q); });
    return p;
  }

  void close_block() {
    const auto pair = [this]() { return ParameterSet::key(block_.names[0], block_.names[1]); };
    switch (block_.kind) {
      case Kind::Material: {
        Material m;
        m.name = block_.names[0];
        m.line = block_.line;
        set_.materials_.push_back(m);
        break;
      }
      case Kind::Linear: set_.linear_[pair()] = {linear_params(), block_.line}; break;
      case Kind::Wall: set_.wall_[block_.names[0]] = {linear_params(), block_.line}; break;
      case Kind::Vepd: set_.vepd_[pair()] = {vepd_params(), block_.line}; break;
    }
    open_ = false;
  }

  ParameterSet set_;
  int line_ = 0;
  bool have_tag_ = false;
  int tag_line_ = 0;
  int units_line_ = 0;
  bool open_ = false;
  Block block_;
};

ParameterSet parse_parameter_text(const std::string& text, const std::string& name_for_errors) {
  return ParameterFileParser(name_for_errors).parse(text);
}

ParameterSet read_parameter_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ParameterFileError(path, 0, "cannot read the parameter file: it is a directory; give the file's path");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw ParameterFileError(path, 0, std::string("cannot open the parameter file (") +
                                          (err ? std::strerror(err) : "unknown error") +
                                          "); check the file name and the directory");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParameterFileError(path, 0, "cannot read the parameter file (I/O error)");
  return parse_parameter_text(text.str(), path);
}

}  // namespace vepd
