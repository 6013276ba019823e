// H∞ norm of lightly damped systems (thesis A's regime, every mode ζ = 0.005) of order 8, 16 and
// 64 (issue 4), in a dense random basis and in modal form. Built natively and to WASM; natively
// the same systems also go through GNU Octave's norm(sys, Inf) (octave-control, SLICOT AB13DD),
// timed inside one Octave process (tic/toc per call, median over the same number of calls: no
// process start-up in the numbers). REF "hamiltonian_test" is our own Bruinsma–Steinbuch
// iteration alone (HinfMethod::kHamiltonian), the default before the modal bound.
//
// Equal accuracy: our HinfNorm returns the norm to about 1e-12 relative (tolerance 1e-8 on the
// certified upper bound; the reported value is attained at the polished peak), so Octave is timed
// at AB13DD tolerance 1e-10 (REF tool "octave"); Octave's default tolerance, 0.01 (a 1 % bound),
// is timed as well (REF tool "octave_tol_0.01"). The relative difference of the norms is printed.
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cross_timing.h"
#include "lti/hinf_norm.h"
#ifndef __EMSCRIPTEN__
#include "../tests/support/octave_runner.h"
#endif

namespace {

constexpr int kReps = 21;

// Uniform (0, 1) and standard normal (Box–Muller) numbers from the raw output of mt19937, which
// the standard fixes: std::*_distribution are implementation-defined (libstdc++ natively, libc++
// in the WASM build), and both builds must time the same systems.
struct Random {
  std::mt19937 rng;
  explicit Random(unsigned seed) : rng(seed) {}
  double Uniform() { return (rng() + 0.5) / 4294967296.0; }
  double Normal() {
    const double a = Uniform(), b = Uniform();  // in this order in both builds
    return std::sqrt(-2.0 * std::log(a)) * std::cos(2.0 * M_PI * b);
  }
};

// Modal model with order/2 modes, ωn log-spaced over [1, 1000] rad/s (jittered), ζ = 0.005,
// random input and output vectors, in a dense random basis (condition number below ~10).
ew::lti::StateSpace LightlyDamped(int order, unsigned seed, bool dense_basis) {
  Random r(seed);
  const int n = order;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n / 2; ++k) {
    const double wn = std::pow(1000.0, (k + 0.5 * r.Uniform()) / (n / 2)), z = 0.005;
    const double sr = -z * wn, si = wn * std::sqrt(1 - z * z);
    A(2 * k, 2 * k) = sr; A(2 * k, 2 * k + 1) = si; A(2 * k + 1, 2 * k) = -si; A(2 * k + 1, 2 * k + 1) = sr;
  }
  Eigen::MatrixXd B(n, 1), C(1, n);
  for (long i = 0; i < n; ++i) B(i) = r.Normal(), C(i) = r.Normal();
  if (!dense_basis) return {A, B, C, Eigen::MatrixXd::Zero(1, 1)};
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j) T(i, j) += 0.3 * r.Normal() / std::sqrt(n);
  const Eigen::MatrixXd Ti = T.inverse();
  return {T * A * Ti, T * B, C * Ti, Eigen::MatrixXd::Zero(1, 1)};
}

// The dense basis (A full) is the general case and the closed loops' (plant, controller and
// weight coupled); the modal form (A real block diagonal, the same poles and residues) is how the
// engine's structural models arrive.
std::string CaseName(int order, bool dense_basis) {
  return std::string(dense_basis ? "hinf_lightly_damped_order" : "hinf_modal_form_order") + std::to_string(order);
}

}  // namespace

int main() {
  std::vector<int> orders;
  std::vector<bool> dense;
  std::vector<std::string> names;
  std::vector<ew::lti::StateSpace> systems;
  std::vector<double> ours;
  for (bool dense_basis : {true, false})
    for (int order : {8, 16, 64}) {
      orders.push_back(order);
      dense.push_back(dense_basis);
      names.push_back(CaseName(order, dense_basis));
      systems.push_back(LightlyDamped(order, 4000 + order, dense_basis));
    }
  for (size_t k = 0; k < systems.size(); ++k) {
    const int order = orders[k];
    const ew::lti::StateSpace& s = systems[k];
    ew::lti::HinfResult h;
    ew::bench::Case(names[k], [&] { h = ew::lti::HinfNorm(s); }, kReps);
    if (h.status != ew::lti::HinfStatus::kOk) {
      std::printf("order %d: %s\n", order, h.message.c_str());
      return 1;
    }
    std::printf("%s: ||G||inf = %.15g at %.10g rad/s, %d Hamiltonian iterations, %d intervals: %s\n",
                names[k].c_str(), h.norm, h.peak_frequency, h.iterations, h.intervals, h.message.c_str());
    // The Hamiltonian test alone (what the engine did before the modal bound), for the record.
    ew::lti::HinfOptions hamiltonian;
    hamiltonian.method = ew::lti::HinfMethod::kHamiltonian;
    ew::lti::HinfResult hh;
    ew::bench::Reference(names[k], "hamiltonian_test",
                         ew::bench::MedianSeconds([&] { hh = ew::lti::HinfNorm(s, hamiltonian); }, kReps), kReps);
    std::printf("%s: Hamiltonian test alone %.15g, |modal/hamiltonian - 1| = %.1e\n", names[k].c_str(),
                hh.norm, std::fabs(h.norm / hh.norm - 1.0));
    ours.push_back(h.norm);
  }
#ifndef __EMSCRIPTEN__
  std::ostringstream m;
  m << "systems = {\n";
  for (const auto& s : systems) m << "  " << ew::octave::StateSpaceLiteral(s) << "\n";
  m << "};\n"
       "fid = fopen('out.txt', 'w');\n"
       "for tol = [1e-10, 0.01]\n"
       "  for i = 1:numel(systems)\n"
       "    g = norm(systems{i}, Inf, tol);\n"  // warm-up
       "    t = zeros(1, " << kReps << ");\n"
       "    for r = 1:numel(t)\n"
       "      t0 = tic; g = norm(systems{i}, Inf, tol); t(r) = toc(t0);\n"
       "    end\n"
       "    fprintf(fid, '%.17g %d %.17g %.17g %d\\n', tol, i, g, median(t), numel(t));\n"
       "  end\n"
       "end\n"
       "fclose(fid);\n";
  const ew::octave::OctaveRun run = ew::octave::RunOctave(m.str());
  if (!run.ok || run.rows.size() != 2 * systems.size()) {
    std::printf("Octave reference not timed (is octave-control installed?) %s\n", run.log.c_str());
    return 0;
  }
  for (const auto& row : run.rows) {
    const int i = static_cast<int>(row[1]) - 1;
    const bool tight = row[0] < 1e-3;
    const std::string tool = tight ? "octave" : "octave_tol_0.01";
    ew::bench::Reference(names[i], tool, row[3], static_cast<int>(row[4]));
    std::printf("%s: %s norm(sys, Inf, %g) = %.15g, |ours/octave - 1| = %.1e\n", names[i].c_str(),
                tool.c_str(), row[0], row[2], std::fabs(ours[i] / row[2] - 1.0));
  }
#endif
  return 0;
}
