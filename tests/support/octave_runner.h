// Running GNU Octave (with the control package) from the native tests and benchmarks: models as
// Octave source with round-trip precision, one `octave --eval` process per script in a temporary
// folder, and the numbers the script wrote back. Native only; header-only, shared by
// tests/engine/lti_octave_test.cc and bench/hinf_cross.cc.
#pragma once

#ifndef __EMSCRIPTEN__

#include <stdlib.h>  // mkdtemp

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "lti/state_space.h"

namespace ew::octave {

/// A matrix as an Octave literal, 17 significant digits (round trip of doubles); [] when empty.
inline std::string MatrixLiteral(const Eigen::MatrixXd& m) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (long i = 0; i < m.rows(); ++i) {
    for (long j = 0; j < m.cols(); ++j) s << (j ? " " : "") << m(i, j);
    if (i + 1 < m.rows()) s << "; ";
  }
  s << "]";
  return s.str();
}

/// `ss(A, B, C, D)` of octave-control.
inline std::string StateSpaceLiteral(const lti::StateSpace& s) {
  return "ss(" + MatrixLiteral(s.A) + ", " + MatrixLiteral(s.B) + ", " + MatrixLiteral(s.C) + ", " +
         MatrixLiteral(s.D) + ")";
}

struct OctaveRun {
  bool ok = false;   // Octave ran the script to its end (exit status 0)
  std::string log;   // exit status and everything Octave printed
  /// The lines of the file `out.txt` the script wrote in its working folder, as numbers
  /// (Octave's "NaN", "Inf", "-Inf" included).
  std::vector<std::vector<double>> rows;
};

/// Runs `script` as `octave --no-gui --quiet --eval "pkg load control; <script>"` in a fresh
/// temporary folder (removed afterwards). The script writes its results to "out.txt".
inline OctaveRun RunOctave(const std::string& script) {
  namespace fs = std::filesystem;
  OctaveRun run;
  std::string tmpl = (fs::temp_directory_path() / "ew_octave_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) {
    run.log = "cannot create a temporary folder from " + tmpl;
    return run;
  }
  const fs::path dir(tmpl);
  {
    std::ofstream f(dir / "ew_script.m");
    f << script;
  }
  const std::string cmd = "cd '" + dir.string() +
                          "' && octave --no-gui --quiet --no-window-system --eval "
                          "\"pkg load control; ew_script\" > octave.log 2>&1";
  const int rc = std::system(cmd.c_str());
  {
    std::ifstream lf(dir / "octave.log");
    std::stringstream ls;
    ls << lf.rdbuf();
    run.log = "exit status " + std::to_string(rc) + ", output:\n" + ls.str();
  }
  run.ok = rc == 0;
  std::ifstream in(dir / "out.txt");
  std::string line;
  while (run.ok && std::getline(in, line)) {
    std::istringstream ss(line);
    std::vector<double> row;
    std::string tok;
    while (ss >> tok) {
      const double inf = std::numeric_limits<double>::infinity();
      if (tok == "NaN" || tok == "nan") row.push_back(std::numeric_limits<double>::quiet_NaN());
      else if (tok == "Inf" || tok == "inf") row.push_back(inf);
      else if (tok == "-Inf" || tok == "-inf") row.push_back(-inf);
      else row.push_back(std::stod(tok));
    }
    run.rows.push_back(std::move(row));
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return run;
}

}  // namespace ew::octave

#endif  // __EMSCRIPTEN__
