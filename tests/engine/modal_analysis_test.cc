// Modal analysis: dense vs shift-invert, residuals, normalization, ordering, mode switches.
#include <gtest/gtest.h>

#include <cmath>

#include "modal/modal_analysis.h"
#include "modal/mode_ordering.h"
#include "structure/beam.h"
#include "structure/block_with_hole.h"

namespace ew::modal {
namespace {

structure::BlockWithHoleModel Block(int nx, int ny, double hy) {
  structure::BlockWithHoleSpec s;
  s.nx = nx;
  s.ny = ny;
  s.Hy_percent = hy;
  return structure::BuildBlockWithHole(s);
}

void ExpectNormalized(const SparseMatrix& M, const ModalResult& r) {
  for (long i = 0; i < r.modes.cols(); ++i) {
    const Eigen::VectorXd phi = r.modes.col(i);
    EXPECT_NEAR(phi.dot(M * phi), 1.0, 1e-10) << "modal mass of mode " << i + 1;  // μ_r = 1
    EXPECT_GT(phi(FirstSignificantEntry(phi)), 0.0) << "sign of mode " << i + 1;
  }
}

TEST(ModalAnalysis, ShiftInvertMatchesDenseOnMediumMesh) {
  // 13 × 25 nodes with a 25 % hole: 587 free dofs, small enough for the dense solver (which
  // computes all n eigenpairs, O(n³): about 5 s at 1 661 dofs).
  structure::BlockWithHoleModel m = Block(13, 25, 25);
  ASSERT_EQ(m.fe.size(), 587);
  ModalOptions dense{.num_modes = 8, .method = ModalMethod::kDense};
  ModalOptions sparse{.num_modes = 8, .method = ModalMethod::kShiftInvert};
  ModalResult d = ComputeModes(m.fe.K, m.fe.M, dense);
  ModalResult s = ComputeModes(m.fe.K, m.fe.M, sparse);
  ASSERT_TRUE(d.ok()) << d.message;
  ASSERT_TRUE(s.ok()) << s.message;
  EXPECT_EQ(d.method, "dense");
  EXPECT_EQ(s.method, "shift-invert");
  EXPECT_EQ(s.rigid_body_modes, 1);  // x translation on the rollers
  EXPECT_EQ(s.eigenvalues(0), 0.0);
  for (int i = 1; i < 8; ++i)
    EXPECT_NEAR(s.eigenvalues(i), d.eigenvalues(i), 1e-9 * d.eigenvalues(i)) << "mode " << i + 1;
  // Same normalized shapes (flexible modes are simple here, so they agree up to round-off).
  for (int i = 0; i < 8; ++i) EXPECT_GT(Mac(s.modes.col(i), d.modes.col(i)), 1 - 1e-9);
  EXPECT_LT(s.residual_max, 1e-10);
  EXPECT_LT(d.residual_max, 1e-10);
  ExpectNormalized(m.fe.M, s);
  ExpectNormalized(m.fe.M, d);
}

TEST(ModalAnalysis, ShiftInvertResidualsOnLargerMesh) {
  structure::BlockWithHoleModel m = Block(41, 81, 5);  // 6 487 free dofs
  ModalResult r = ComputeModes(m.fe.K, m.fe.M, {.num_modes = 8});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.method, "shift-invert");  // kAuto above dense_limit
  for (int i = 0; i < 8; ++i) {
    EXPECT_LT(r.relative_residuals(i), 1e-10) << "mode " << i + 1;
    EXPECT_LT(r.residuals(i), 1e-10 * (m.fe.K.norm() + r.eigenvalues(i) * m.fe.M.norm()));
  }
  for (int i = 1; i < 8; ++i) EXPECT_GT(r.eigenvalues(i), r.eigenvalues(i - 1));
  ExpectNormalized(m.fe.M, r);
}

TEST(ModalAnalysis, NestedDissectionOrderingGivesTheSameModes) {
  structure::BlockWithHoleModel m = Block(41, 81, 30);
  ModalOptions amd{.num_modes = 6, .method = ModalMethod::kShiftInvert};
  ModalOptions nd = amd;
  nd.ordering = m.NestedDissectionOrdering();
  ASSERT_EQ(static_cast<long>(nd.ordering.size()), m.fe.size());
  ModalResult a = ComputeModes(m.fe.K, m.fe.M, amd), b = ComputeModes(m.fe.K, m.fe.M, nd);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(b.eigenvalues(i), a.eigenvalues(i), 1e-10 * a.eigenvalues(i));
  EXPECT_LT(b.residual_max, 1e-10);
  nd.ordering[0] = nd.ordering[1];  // not a permutation
  ModalResult bad = ComputeModes(m.fe.K, m.fe.M, nd);
  EXPECT_EQ(bad.status, ModalStatus::kInvalidOptions);
  EXPECT_EQ(bad.message, "ordering: expected a permutation of the " + std::to_string(m.fe.size()) +
                             " free dofs");
}

TEST(ModalAnalysis, EveryLinearSolverGivesTheSameModes) {
  // Supernodal (the default), Eigen's simplicial LDLT and, in native builds, CHOLMOD; with AMD
  // and with the grid's nested dissection.
  structure::BlockWithHoleModel m = Block(41, 81, 30);
  ModalOptions base{.num_modes = 6, .method = ModalMethod::kShiftInvert,
                    .linear_solver = LinearSolver::kSimplicialLdlt};
  const ModalResult ref = ComputeModes(m.fe.K, m.fe.M, base);
  ASSERT_TRUE(ref.ok()) << ref.message;
  EXPECT_EQ(ref.linear_solver, "simplicial-ldlt");
  std::vector<std::pair<LinearSolver, std::string>> solvers = {
      {LinearSolver::kAuto, "supernodal-llt"}, {LinearSolver::kSupernodalLlt, "supernodal-llt"}};
  if (CholmodAvailable()) solvers.push_back({LinearSolver::kCholmodSupernodal, "cholmod-supernodal"});
  for (const auto& [solver, name] : solvers)
    for (bool nested : {false, true}) {
      ModalOptions o = base;
      o.linear_solver = solver;
      if (nested) o.ordering = m.NestedDissectionOrdering();
      const ModalResult r = ComputeModes(m.fe.K, m.fe.M, o);
      ASSERT_TRUE(r.ok()) << name << ": " << r.message;
      EXPECT_EQ(r.linear_solver, name);
      EXPECT_GT(r.factor_entries, m.fe.size());
      EXPECT_EQ(r.rigid_body_modes, 1);
      for (int i = 1; i < 6; ++i)
        EXPECT_NEAR(r.eigenvalues(i), ref.eigenvalues(i), 1e-10 * ref.eigenvalues(i)) << name << " mode " << i + 1;
      for (int i = 0; i < 6; ++i) EXPECT_GT(Mac(r.modes.col(i), ref.modes.col(i)), 1 - 1e-9) << name;
      EXPECT_LT(r.residual_max, 1e-10) << name;
    }
  if (!CholmodAvailable()) {
    ModalOptions o = base;
    o.linear_solver = LinearSolver::kCholmodSupernodal;
    const ModalResult r = ComputeModes(m.fe.K, m.fe.M, o);
    EXPECT_EQ(r.status, ModalStatus::kInvalidOptions);
    EXPECT_EQ(r.message,
              "linear_solver: cholmod_supernodal is not available in this build (CHOLMOD is "
              "native-only); use auto, supernodal_llt or simplicial_ldlt");
  }
}

TEST(ModalAnalysis, ShiftInvertOnTheThesisBCantilever) {
  structure::AssembledModel fe = structure::AssembleBeam(structure::ThesisBCantilever());
  ModalResult r = ComputeModes(fe.K, fe.M, {.num_modes = 3, .method = ModalMethod::kShiftInvert});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.eigenvalues(0), 3.6346e-2, 0.5e-6);  // thesis B Table 4.2
  EXPECT_NEAR(r.eigenvalues(1), 1.4365, 0.5e-4);
  EXPECT_NEAR(r.eigenvalues(2), 11.470, 0.5e-3);
  EXPECT_LT(r.residual_max, 1e-12);
}

TEST(ModalAnalysis, ReportsBadOptionsAndIndefiniteShift) {
  structure::AssembledModel fe = structure::AssembleBeam(structure::ThesisBCantilever());
  ModalResult bad = ComputeModes(fe.K, fe.M, {.num_modes = 0});
  EXPECT_EQ(bad.status, ModalStatus::kInvalidOptions);
  EXPECT_EQ(bad.message, "num_modes: expected at least 1, got 0");
  ModalResult pos = ComputeModes(fe.K, fe.M, {.num_modes = 2, .shift = 1.0});
  EXPECT_EQ(pos.status, ModalStatus::kInvalidOptions);
  // K with a negative direction: LDLᵀ of K − σM finds a negative pivot.
  SparseMatrix Kneg = -SparseMatrix(fe.K);
  ModalResult ind = ComputeModes(Kneg, fe.M, {.num_modes = 2, .method = ModalMethod::kShiftInvert});
  EXPECT_EQ(ind.status, ModalStatus::kFactorizationFailed);
}

TEST(ModeOrdering, MacResidualAndPermutation) {
  Eigen::VectorXd a(3), b(3);
  a << 1, 2, 3;
  b << -2, -4, -6;
  EXPECT_DOUBLE_EQ(Mac(a, b), 1.0);
  EXPECT_DOUBLE_EQ(ShapeResidual(a, b), 1 + 2 + 3);  // eq. (3-12): Σ ||a| − |b||
  Eigen::MatrixXd ref = Eigen::MatrixXd::Identity(4, 3);
  Eigen::MatrixXd modes(4, 3);
  modes.col(0) = ref.col(2);
  modes.col(1) = ref.col(0) + 0.1 * ref.col(1);
  modes.col(2) = -ref.col(1);
  std::vector<int> p = OrderByShape(modes, ref);
  EXPECT_EQ(p, (std::vector<int>{1, 2, 0}));
  EXPECT_TRUE(PermuteColumns(modes, p).col(2).isApprox(ref.col(2)));
  // r_φ of eq. (3-12) compares magnitudes entry by entry; here it picks the same order.
  EXPECT_EQ(OrderByShape(modes, ref, ShapeMeasure::kResidual), p);
}

// Thesis A §6-3 (FINDINGS.md): on 101 × 201 and 201 × 401 meshes, modes 4 ↔ 5 switch between
// Hy = 27 and 28 %, 2 ↔ 3 between 35 and 36 % and again between 70 and 71 %. 101 × 201 (39 k
// dofs) is the coarsest mesh with 1 % steps; only the pairs around the switches and two quiet
// pairs are solved here, the full sweep is `modal_block_timing --sweep`.
TEST(ModeOrdering, ModeSwitchesOfSection63On101x201) {
  auto shapes = [](double hy) {
    structure::BlockWithHoleModel m = Block(101, 201, hy);
    ModalOptions o{.num_modes = 6};
    o.ordering = m.NestedDissectionOrdering();
    ModalResult r = ComputeModes(m.fe.K, m.fe.M, o);
    EXPECT_TRUE(r.ok()) << r.message;
    EXPECT_LT(r.residual_max, 1e-9);
    return RestrictToDofs(r.modes, m.outer_boundary_dofs);
  };
  struct Case {
    double from, to;
    std::vector<std::pair<int, int>> switches;  // 1-based mode numbers
  };
  const std::vector<Case> cases = {{27, 28, {{4, 5}}},
                                   {35, 36, {{2, 3}}},
                                   {70, 71, {{2, 3}}},
                                   {50, 51, {}}};
  for (const Case& c : cases) {
    std::vector<ModeSwitch> found = DetectModeSwitches({shapes(c.from), shapes(c.to)});
    std::vector<std::pair<int, int>> pairs;
    for (const auto& s : found) pairs.push_back({s.mode_a + 1, s.mode_b + 1});
    EXPECT_EQ(pairs, c.switches) << "Hy " << c.from << " -> " << c.to;
  }
}

}  // namespace
}  // namespace ew::modal
