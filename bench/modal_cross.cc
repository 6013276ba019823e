// Modal analysis of the block with a hole (thesis A ch. 6, Hy = 5 %, 8 lowest modes) on the
// 101 × 201 mesh and the full 201 × 401 thesis mesh (issue 3, performance): medians of the
// assembly (mesh, K, M, nested-dissection order), the factorization of K − σM, the Lanczos
// eigensolve, their sum "solve" and the "total" (assembly to normalized modes and residuals).
// For comparison the same solve with the other factorizations of the build.
//
// Natively it also writes K and M (free dofs, after eliminating the rollers) to Matrix Market
// files in a temporary directory and times SciPy's scipy.sparse.linalg.eigsh(K, k=8, M=M,
// sigma=σ) on them in one python process (bench/modal_cross_scipy.py): REF lines of the
// "solve" case, tool "scipy" (eigsh's default tol = 0) and "scipy-tol1e-10" (eigenwork's
// tolerance). The WASM build of the same program runs our cases only.
//   modal_cross [--small-only]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cross_timing.h"
#include "modal/modal_analysis.h"
#include "sparse/matrix_market.h"
#include "structure/block_with_hole.h"
#include "support/paths.h"

namespace {

using namespace ew;

struct Mesh {
  int nx, ny, reps;
};

struct Samples {
  std::vector<double> assembly, factorization, eigensolve, solve, total;
  std::vector<double> cpu_assembly, cpu_modal;  // process CPU time (native; single-threaded)
};

double Cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void Print(const std::string& name, const std::vector<double>& v) {
  std::printf("BENCH\t%s\t%.9g\t%zu\n", name.c_str(), Median(v), v.size());
  std::fflush(stdout);
}

/// One run from the spec to the normalized modes; adds its times to `s` (unless null).
modal::ModalResult Run(const structure::BlockWithHoleSpec& spec, modal::LinearSolver solver,
                       Samples* s, structure::BlockWithHoleModel* keep = nullptr) {
  const double t0 = bench::Now(), c0 = Cpu();
  structure::BlockWithHoleModel m = structure::BuildBlockWithHole(spec);
  modal::ModalOptions o;
  o.num_modes = 8;
  o.method = modal::ModalMethod::kShiftInvert;
  o.linear_solver = solver;
  o.ordering = m.NestedDissectionOrdering();
  const double t1 = bench::Now(), c1 = Cpu();
  modal::ModalResult r = modal::ComputeModes(m.fe.K, m.fe.M, o);
  const double t2 = bench::Now(), c2 = Cpu();
  if (s) {
    s->cpu_assembly.push_back(c1 - c0);
    s->cpu_modal.push_back(c2 - c1);
    s->assembly.push_back(t1 - t0);
    s->factorization.push_back(r.factorization_seconds);
    s->eigensolve.push_back(r.solve_seconds);
    s->solve.push_back(r.factorization_seconds + r.solve_seconds);
    s->total.push_back(t2 - t0);
  }
  if (keep) *keep = std::move(m);
  return r;
}

/// Warm-up and `reps` timed runs (fewer, at least 3, once `budget_s` is spent).
Samples Repeat(const structure::BlockWithHoleSpec& spec, modal::LinearSolver solver, int reps,
               double budget_s, modal::ModalResult& last) {
  Samples s;
  last = Run(spec, solver, nullptr);
  const double start = bench::Now();
  for (int i = 0; i < reps && last.ok(); ++i) {
    last = Run(spec, solver, &s);
    if (i >= 2 && bench::Now() - start > budget_s) break;
  }
  return s;
}

std::string Python() {
  // Debian's interpreter has python3-scipy; a python3 earlier on PATH (pyenv, venv) may not.
  for (const char* p : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = std::string(p) + " -c 'import scipy.sparse.linalg' 2>/dev/null";
    if (std::system(cmd.c_str()) == 0) return p;
  }
  return {};
}

struct Exported {
  std::string name, k_path, m_path;
  double sigma;
  int reps;
  Eigen::VectorXd eigenvalues;
};

void RunScipy(const std::vector<Exported>& cases) {
  const std::string python = Python();
  if (python.empty()) {
    std::printf("SciPy not available (apt-get install python3-scipy): no reference\n");
    return;
  }
  std::ostringstream cmd;
  cmd << python << " " << ew_test::SourcePath("") << "/bench/modal_cross_scipy.py 1";
  char sigma[64];
  for (const auto& c : cases) {
    std::snprintf(sigma, sizeof sigma, "%.17g", c.sigma);
    cmd << " " << c.name << ":" << c.k_path << ":" << c.m_path << ":8:" << sigma << ":" << c.reps;
  }
  std::FILE* p = popen(cmd.str().c_str(), "r");
  if (!p) return;
  char line[8192];
  while (std::fgets(line, sizeof line, p)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, '\t');) f.push_back(x);
    if (!f.empty() && !f.back().empty() && f.back().back() == '\n') f.back().pop_back();
    if (f.size() == 6 && f[0] == "EIGSH") {
      const std::string tool = f[2] == "default" ? "scipy" : "scipy-" + f[2];
      bench::Reference(f[1] + "_solve", tool, std::atof(f[3].c_str()), std::atoi(f[4].c_str()));
      // Same matrices, same σ: the eigenvalues must agree (flexible modes, relative).
      for (const auto& c : cases) {
        if (c.name != f[1]) continue;
        std::stringstream vs(f[5]);
        double worst = 0;
        long i = 0;
        for (std::string x; std::getline(vs, x, ',') && i < c.eigenvalues.size(); ++i)
          if (c.eigenvalues(i) > 0)
            worst = std::max(worst, std::fabs(std::atof(x.c_str()) - c.eigenvalues(i)) /
                                        c.eigenvalues(i));
        std::printf("%s: %s eigenvalues vs ours: max relative difference %.1e (flexible modes)\n",
                    c.name.c_str(), tool.c_str(), worst);
      }
    } else if (f.size() == 3 && f[0] == "READ") {
      std::printf("%s: SciPy read the Matrix Market files in %s s (not timed)\n", f[1].c_str(),
                  f[2].c_str());
    } else if (f.size() == 2 && f[0] == "INFO") {
      std::printf("reference: %s\n", f[1].c_str());
    }
    std::fflush(stdout);
  }
  pclose(p);
}

}  // namespace

int main(int argc, char** argv) {
  const bool small_only = argc > 1 && std::strcmp(argv[1], "--small-only") == 0;
  std::vector<Mesh> meshes = {{101, 201, 7}, {201, 401, 3}};
  if (small_only) meshes.pop_back();
  std::vector<modal::LinearSolver> others = {modal::LinearSolver::kSimplicialLdlt};
  if (modal::CholmodAvailable()) others.push_back(modal::LinearSolver::kCholmodSupernodal);
  std::vector<Exported> exported;
  const std::filesystem::path dir =
      bench::kWasm ? std::filesystem::path()
                   : std::filesystem::temp_directory_path() /
                         ("ew_modal_cross_" + std::to_string(static_cast<long>(bench::Now() * 1e3)));
  for (const Mesh& mesh : meshes) {
    structure::BlockWithHoleSpec spec;
    spec.nx = mesh.nx;
    spec.ny = mesh.ny;
    spec.Hy_percent = 5;
    const std::string name =
        "modal_block_" + std::to_string(mesh.nx) + "x" + std::to_string(mesh.ny);
    modal::ModalResult r;
    Samples s = Repeat(spec, modal::LinearSolver::kAuto, mesh.reps, 30.0, r);
    if (!r.ok()) {
      std::printf("%s: %s\n", name.c_str(), r.message.c_str());
      return 1;
    }
    std::printf("%s: %ld free dofs, %s factor with %ld entries, %d restarts, %d solves; f [Hz]:",
                name.c_str(), static_cast<long>(r.modes.rows()), r.linear_solver.c_str(),
                r.factor_entries, r.iterations, r.operations);
    for (long i = 0; i < r.omega.size(); ++i) std::printf(" %.2f", r.omega(i) / (2 * M_PI));
    std::printf("; max relative residual %.1e\n", r.residual_max);
    Print(name + "_assembly", s.assembly);
    Print(name + "_factorization", s.factorization);
    Print(name + "_eigensolve", s.eigensolve);
    Print(name + "_solve", s.solve);
    Print(name + "_total", s.total);
    if (!bench::kWasm)  // wall time is what counts; CPU time shows how much of it was waiting
      std::printf("%s: process CPU time, medians: assembly %.3f s, modal analysis %.3f s\n",
                  name.c_str(), Median(s.cpu_assembly), Median(s.cpu_modal));
    for (modal::LinearSolver other : others) {
      modal::ModalResult o;
      Samples so = Repeat(spec, other, 3, 20.0, o);
      if (!o.ok()) {
        std::printf("%s with another factorization: %s\n", name.c_str(), o.message.c_str());
        continue;
      }
      double worst = 0;
      for (long i = 0; i < o.eigenvalues.size(); ++i)
        if (r.eigenvalues(i) > 0)
          worst = std::max(worst, std::fabs(o.eigenvalues(i) - r.eigenvalues(i)) / r.eigenvalues(i));
      std::printf("%s with %s (%ld factor entries, %d solves): eigenvalues within %.1e of the "
                  "default's\n",
                  name.c_str(), o.linear_solver.c_str(), o.factor_entries, o.operations, worst);
      std::string tag = o.linear_solver;
      std::replace(tag.begin(), tag.end(), '-', '_');
      Print(name + "_factorization_" + tag, so.factorization);
      Print(name + "_solve_" + tag, so.solve);
    }
    if (!bench::kWasm) {
      structure::BlockWithHoleModel m;
      Run(spec, modal::LinearSolver::kAuto, nullptr, &m);
      std::filesystem::create_directories(dir);
      Exported e{name, (dir / (name + "_K.mtx")).string(), (dir / (name + "_M.mtx")).string(),
                 r.shift, mesh.reps > 3 ? 5 : 3, r.eigenvalues};
      for (const auto& [path, A] : {std::pair{e.k_path, &m.fe.K}, std::pair{e.m_path, &m.fe.M}})
        if (auto err = sparse::WriteMatrixMarket(path, *A, true); !err.empty()) {
          std::printf("%s\n", err.c_str());
          return 1;
        }
      exported.push_back(e);
    }
  }
  if (!exported.empty()) {
    RunScipy(exported);
    std::filesystem::remove_all(dir);
  }
  return 0;
}
