// Hybrid eigenstructure assignment (thesis B ch. 7) on the 5-dof example of §7.4.1: the open
// loop (Table 7.2), active control alone, Table 7.5 rebuilt from Table 7.4's modifications, every
// pipeline designed here, and the refusals of inconsistent specifications.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/input_error.h"
#include "hybrid/hybrid_pipelines.h"
#include "hybrid/thesis_b_hybrid.h"

namespace ew::hybrid {
namespace {

// Table 7.4 prints kg to 3 decimals and kN/m to 3 (DSM: 2) decimals. The interval a quantity
// takes over the 2^10 corners of that rounding box (kept >= 0): a printed value of Table 7.5
// computed from the unrounded design lies in it (the quantities are smooth and monotone enough
// over so small a box for the corners to bound them; checked against 3000 random points).
std::pair<double, double> RoundingInterval(const Eigen::VectorXd& x, double kn_half,
                                           const std::function<double(const Eigen::VectorXd&)>& f) {
  double lo = f(x), hi = lo;
  for (int corner = 0; corner < 1024; ++corner) {
    Eigen::VectorXd y = x;
    for (int r = 0; r < 10; ++r) {
      const double half = r < 5 ? 0.0005 : kn_half * 1e3;
      y(r) = std::max(0.0, y(r) + ((corner >> r) & 1 ? half : -half));
    }
    const double v = f(y);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

TEST(HybridPipelines, OpenLoopIsTable72) {
  const HybridSpec s = FiveDof();
  Eigen::VectorXd hz;
  Eigen::MatrixXd phi;
  UndampedModes(s.M, s.K, hz, phi);
  const double table72[5] = {22.28, 32.61, 42.92, 52.71, 64.57};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(hz(k), table72[k], 5e-3) << k;
  // Table 7.2's first shape, largest entry (dof 3) 1.
  const Eigen::VectorXd u1 = phi.col(0) / phi(2, 0);
  const double t72[5] = {0.244, 0.460, 1.000, 0.673, 0.358};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(u1(j), t72[j], 5e-4) << j;
}

TEST(HybridPipelines, ActiveOnlyCosinesOfSection741) {
  const HybridSpec s = FiveDof();
  const PipelineReport r = EvaluateDesign(s, Pipeline::kActive, Eigen::VectorXd::Zero(10));
  ASSERT_TRUE(r.ok) << r.message;
  // §7.4.1: 0.0447 (39 Hz) and 0.9988 (55 Hz), printed to 4 decimals.
  EXPECT_NEAR(r.cosine(0), 0.0447, 5e-5);
  EXPECT_NEAR(r.cosine(1), 0.9988, 5e-5);
  // The closed-loop eigenvector is the projection (7.22): its cosine is the subspace's.
  EXPECT_NEAR(r.cos_before(0), r.cosine(0), 1e-9);
  EXPECT_NEAR(r.cos_before(1), r.cosine(1), 1e-9);
  // Exact frequencies, no spill-over, (7.5) satisfied by the assigned pairs.
  EXPECT_LT(r.freq_error_hz.maxCoeff(), 1e-8);
  EXPECT_LT(r.active.assignment_residual, 1e-10);
  EXPECT_LT(r.active.spillover_hz, 1e-8);
  EXPECT_LT(r.active.max_imag_rel, 1e-8);
  EXPECT_EQ(r.active.replaced[0], 2);  // 42.92 Hz is replaced by 39 Hz
  EXPECT_EQ(r.active.replaced[1], 3);  // 52.71 Hz by 55 Hz
  // Table 7.5, "Active control [35]": ||G|| = 2.4946e6 (5 digits).
  EXPECT_NEAR(r.norm_G, 2.4946e6, 50.0);
  EXPECT_EQ(r.norm_dM, 0.0);
  EXPECT_EQ(r.norm_dK, 0.0);
}

struct Column {
  Pipeline pipeline;
  Eigen::VectorXd x;
  double kn_half;  // half of the last printed kN/m digit
  double cos1, cos2, dM, dK, G;
};

TEST(HybridPipelines, Table75FromTable74) {
  const HybridSpec s = FiveDof();
  const Column cols[] = {
      {Pipeline::kDsmActive, FiveDofTable74Dsm(), 0.005, 0.9854, 0.9998, 2.6375, 2.1452e5, 2.7771e4},
      {Pipeline::kAlg1Guess1, FiveDofTable74Alg1Guess1(), 0.0005, 1.0000, 1.0000, 3.6931, 7.9668e4, 9.7315e6},
      {Pipeline::kAlg1Guess2, FiveDofTable74Alg1Guess2(), 0.0005, 1.0000, 0.9999, 4.0052, 1.7920e5, 1.2541e6},
      {Pipeline::kAlg2, FiveDofTable74Alg2(), 0.0005, 0.9941, 1.0000, 2.9403, 2.8689e5, 4.2038e4},
  };
  for (const Column& c : cols) {
    SCOPED_TRACE(PipelineTitle(c.pipeline));
    const PipelineReport r = EvaluateDesign(s, c.pipeline, c.x);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_LT(r.freq_error_hz.maxCoeff(), 1e-8);  // 0.000 in every active column
    EXPECT_LT(r.active.spillover_hz, 1e-8);
    EXPECT_NEAR(r.cosine(0), c.cos1, 5e-5);
    // DSM + active, 55 Hz: 0.999746 from the printed modifications against 0.9998 printed (one
    // unit of the last digit; documented in docs/validation_notes/hybrid_5dof.md).
    EXPECT_NEAR(r.cosine(1), c.cos2, c.pipeline == Pipeline::kDsmActive ? 6e-5 : 5e-5);
    // Norms: the printed value within the interval Table 7.4's rounding allows (plus half a
    // printed digit).
    auto norm_of = [&](int which) {
      return [&, which](const Eigen::VectorXd& x) {
        const PipelineReport q = EvaluateDesign(s, c.pipeline, x);
        return which == 0 ? q.norm_dM : which == 1 ? q.norm_dK : q.norm_G;
      };
    };
    const double printed[3] = {c.dM, c.dK, c.G};
    const double digit[3] = {5e-5, c.dK * 5e-5, c.G * 5e-5};
    for (int which = 0; which < 3; ++which) {
      const auto [lo, hi] = RoundingInterval(c.x, c.kn_half, norm_of(which));
      EXPECT_GE(printed[which], lo - digit[which]) << "norm " << which;
      EXPECT_LE(printed[which], hi + digit[which]) << "norm " << which;
    }
  }
  // The DSM column without control: cosines and norms as printed, frequency errors not (see the
  // note: 0.0647 and 0.0044 Hz here against 0.068 and 0.020; the rounding moves them by at most
  // 0.0022 and 0.0044 Hz).
  const PipelineReport d = EvaluateDesign(s, Pipeline::kDsm, FiveDofTable74Dsm());
  ASSERT_TRUE(d.ok) << d.message;
  EXPECT_NEAR(d.cosine(0), 0.9964, 5e-5);
  EXPECT_NEAR(d.cosine(1), 0.9997, 5e-5);
  EXPECT_NEAR(d.norm_dM, 2.6375, 5e-5);
  EXPECT_NEAR(d.norm_dK, 2.1452e5, 5.0);
  EXPECT_NEAR(d.freq_error_hz(0), 0.0647, 5e-4);
  EXPECT_NEAR(d.freq_error_hz(1), 0.0044, 5e-4);
  EXPECT_EQ(d.norm_G, 0.0);
}

TEST(HybridPipelines, ModificationsAtActuatedDofsLeaveTheSubspace) {
  // c_i changes only in rows 1, 2 (= span B) when m1, m2, kg1, kg2 change: rank [B | c] and so the
  // cosines of every active pipeline do not depend on them (Table 7.4's values there are
  // arbitrary), while the gain does.
  const HybridSpec s = FiveDof();
  const Eigen::VectorXd x = FiveDofTable74Alg1Guess1();
  Eigen::VectorXd y = x;
  y(0) = 0.3, y(1) = 1.1, y(5) = 400e3, y(6) = 7e3;
  const PipelineReport a = EvaluateDesign(s, Pipeline::kAlg1Guess1, x);
  const PipelineReport b = EvaluateDesign(s, Pipeline::kAlg1Guess1, y);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NEAR(a.cos_after(0), b.cos_after(0), 1e-12);
  EXPECT_NEAR(a.cos_after(1), b.cos_after(1), 1e-12);
  EXPECT_NEAR(a.cosine(0), b.cosine(0), 1e-9);
  EXPECT_GT(std::abs(a.norm_G - b.norm_G), 1e3);
}

TEST(HybridPipelines, EveryPipelineDesignedHere) {
  const HybridSpec s = FiveDof();
  const std::vector<PipelineReport> reps = RunPipelines(s);
  ASSERT_EQ(reps.size(), 6u);
  for (const PipelineReport& r : reps) {
    SCOPED_TRACE(PipelineTitle(r.pipeline));
    ASSERT_TRUE(r.ok) << r.message << " / " << r.design.status;
    EXPECT_LE(r.design.bounds_violation, 1e-9);
    for (int q = 0; q < 10; ++q) {
      EXPECT_GE(r.x(q), s.parameters[q].lower - 1e-9);
      EXPECT_LE(r.x(q), s.parameters[q].upper * (1 + 1e-12));
    }
    if (r.pipeline == Pipeline::kActive || r.pipeline == Pipeline::kDsm) continue;
    // The requirement and Table 7.5: zero frequency error, cosines >= 0.994.
    EXPECT_LT(r.freq_error_hz.maxCoeff(), 1e-8);
    EXPECT_LT(r.active.spillover_hz, 1e-8);
    if (r.pipeline != Pipeline::kDsmActive) {
      EXPECT_GE(r.cosine(0), 0.994);
      EXPECT_GE(r.cosine(1), 0.994);
      // The shaped subspace: far better than the 0.0447 of active control alone.
      EXPECT_GT(r.cos_after(0), 0.999);
    }
    // Algorithm 1 puts every c_i into span B (rank [B | c] = N_B); Algorithm 2's nuclear norm
    // instead shrinks the c_i (u_i close to an eigenvector of the modified system), whose
    // direction then stays far from span B although the cosine above is reached.
    if (r.pipeline == Pipeline::kAlg1Guess1 || r.pipeline == Pipeline::kAlg1Guess2)
      EXPECT_LT(r.design.rank_residual, 0.05);
  }
  // Algorithm 1: R R^T = I held.
  EXPECT_LT(reps[3].design.orthogonality, 1e-6);
  EXPECT_LT(reps[4].design.orthogonality, 1e-6);
}

TEST(HybridPipelines, BadInputIsRefusedWithTheFieldAndReason) {
  auto expect_refused = [](const HybridSpec& s, const std::string& field, const std::string& reason) {
    try {
      s.Validate();
      ADD_FAILURE() << "accepted; expected " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  {
    HybridSpec s = FiveDof();
    s.targets[1].u = Eigen::VectorXd::Ones(4);
    expect_refused(s, "hybrid.targets[1].u", "a vector of 5 entries");
  }
  {
    HybridSpec s = FiveDof();
    s.parameters[3].lower = 3.0;
    expect_refused(s, "hybrid.parameters[3].bounds", "lower 3 > upper 2");
  }
  {
    HybridSpec s = FiveDof();
    s.clamped = {1};
    s.targets[0].u(1) = 0.0;
    s.targets[1].u(1) = 0.0;
    expect_refused(s, "hybrid.actuators[1]", "dof 1 is clamped");
  }
  {
    HybridSpec s = FiveDof();
    s.clamped = {4};
    expect_refused(s, "hybrid.targets[0].u[4]", "dof 4 is clamped");
  }
  {
    HybridSpec s = FiveDof();
    s.actuators = {0, 0};
    expect_refused(s, "hybrid.actuators[1]", "actuated twice");
  }
  {
    HybridSpec s = FiveDof();
    s.targets[0].frequency_hz = -39;
    expect_refused(s, "hybrid.targets[0].frequency_hz", "a positive frequency");
  }
  // Modifications of the wrong length for a given design.
  EXPECT_THROW(EvaluateDesign(FiveDof(), Pipeline::kAlg2, Eigen::VectorXd::Zero(9)), InputError);
}

TEST(HybridPipelines, ClampedDofsAreRemoved) {
  // Clamping dof 5 (u = 0 there) gives the 4-dof chain: the design runs on the reduced model.
  HybridSpec s = FiveDof();
  s.clamped = {4};
  s.targets[1].u(4) = 0.0;  // already 0
  s.targets[0].u(4) = 0.0;
  const HybridSpec r = s.Reduced();
  EXPECT_EQ(r.dofs(), 4);
  EXPECT_EQ(r.targets[0].u.size(), 4);
  EXPECT_EQ(r.actuators, (std::vector<int>{0, 1}));
  const PipelineReport a = EvaluateDesign(s, Pipeline::kActive, Eigen::VectorXd::Zero(10));
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_EQ(a.G.rows(), 4);
}

}  // namespace
}  // namespace ew::hybrid
