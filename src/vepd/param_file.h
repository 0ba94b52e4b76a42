// vepd/param_file.h -- the contact-parameter file (potentials/*.vepd): reader and lookup.
//
// Plain C++17, no LAMMPS.  The format is documented in potentials/README.md.
// A file declares materials (the names pair_coeff maps atom types to) and, per
// (unordered) material pair, a `linear` law and optionally a `vepd` bond law,
// plus a `wall` linear law per material.  Values are SI (`units si`).
//
// Every error is a ParameterFileError whose what() reads "<path>:<line>: <problem>"
// ("<path>: <problem>" when there is no line, e.g. the file cannot be opened).
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vepd/params.h"

namespace vepd {

class ParameterFileError : public std::runtime_error {
 public:
  ParameterFileError(const std::string& path, int line, const std::string& problem);
  const std::string& path() const { return path_; }
  int line() const { return line_; }  // 0: no line (file not found / unreadable)
  const std::string& problem() const { return problem_; }

 private:
  std::string path_;
  int line_;
  std::string problem_;
};

struct Material {
  std::string name;
  int line = 0;             // line of the `material` block
};

class ParameterSet {
 public:
  using Pair = std::pair<std::string, std::string>;  // (a, b) with a <= b

  const std::vector<Material>& materials() const { return materials_; }
  const Material* material(const std::string& name) const;  // nullptr if unknown
  // Symmetric in (a, b); nullptr if the file has no such block.
  const LinearParams* linear(const std::string& a, const std::string& b) const;
  const VepdParams* vepd(const std::string& a, const std::string& b) const;  // nullptr: not bonded
  const LinearParams* wall(const std::string& a) const;
  const std::string& path() const { return path_; }

  // Source line of a block (0 if there is none), for error messages of the adapters
  // (e.g. a geometry-dependent check such as vepd::require_softening).
  int linear_line(const std::string& a, const std::string& b) const;
  int vepd_line(const std::string& a, const std::string& b) const;
  int wall_line(const std::string& a) const;
  // "<path>:<line>" of a block, "" if none.
  std::string where_linear(const std::string& a, const std::string& b) const;
  std::string where_vepd(const std::string& a, const std::string& b) const;
  std::string where_wall(const std::string& a) const;

  // The pairs that have a block, sorted, each as (a, b) with a <= b.
  std::vector<Pair> linear_pairs() const;
  std::vector<Pair> vepd_pairs() const;

  static Pair key(const std::string& a, const std::string& b) {
    return a <= b ? Pair(a, b) : Pair(b, a);
  }

 private:
  friend class ParameterFileParser;
  template <class T>
  struct Entry {
    T params;
    int line = 0;
  };
  std::string path_;
  std::vector<Material> materials_;
  std::map<Pair, Entry<LinearParams>> linear_;
  std::map<Pair, Entry<VepdParams>> vepd_;
  std::map<std::string, Entry<LinearParams>> wall_;
};

// Reads and checks a file (throws ParameterFileError).
ParameterSet read_parameter_file(const std::string& path);
// Same, from text; name_for_errors stands for the path in messages and in path().
ParameterSet parse_parameter_text(const std::string& text, const std::string& name_for_errors);

}  // namespace vepd
