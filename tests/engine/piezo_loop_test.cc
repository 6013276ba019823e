// Thesis B ch. 8 on the example's beam: the added-mass design (Table 8.3 as far as the geometry
// and the desired shape, drawn only in figure 8.5, allow), the active 50 Hz pole, the reduced
// modal Kalman observer (§8.5) and the sampled closed loop (§8.7).
#include <gtest/gtest.h>

#include <cmath>

#include "io/project.h"
#include "piezo/observer.h"
#include "piezo/piezo_beam.h"
#include "study/study.h"
#include "support/paths.h"

namespace ew {
namespace {

using Eigen::VectorXd;
constexpr double kOmega = 2 * M_PI * 50;

piezo::PiezoBeamSpec ExampleSpec() {
  const io::Project p = LoadProjectFile(ew_test::SourcePath("/assets/examples/piezo_beam.json"));
  piezo::PiezoBeamSpec s;
  s.beam = std::get<structure::BeamModel>(p.model.structure->spec);
  return s;
}

struct Designed {
  piezo::PiezoBeamSpec spec = ExampleSpec();
  VectorXd desired = piezo::ConfinedDesiredShape(spec, 4);
  piezo::MassDesignResult design;
  piezo::PiezoPlant plant;
  Designed() {
    piezo::MassDesignOptions o;
    o.grid = 11;
    design = piezo::DesignAddedMasses(spec, desired, kOmega, o, "s");
    plant = piezo::BuildPlant(spec, piezo::DesignMasses(spec, design.masses));
  }
};

const Designed& D() {
  static const Designed d;
  return d;
}

TEST(PiezoDesign, MassesWidenTheAllowableSubspace) {
  const auto& r = D().design;
  ASSERT_TRUE(r.ok) << r.message;
  // Ours (desired: the outer half as a cantilever clamped at node 4): active only 0.8948, hybrid
  // 0.96392 with m1 = 0, m2 = 169.49 g. Thesis (its own desired shape, figure 8.5): 0.3767 and
  // 0.9929 with m1 = 70.6 g, m2 = 200 g: not reproduced (docs/validation_notes/piezo_beam.md).
  EXPECT_NEAR(r.cosine_active_only, 0.8948, 5e-4);
  EXPECT_NEAR(r.cosine, 0.96392, 5e-5);
  EXPECT_NEAR(r.masses[0], 0.0, 1e-6);
  EXPECT_NEAR(r.masses[1], 0.16949, 1e-4);
  for (long i = 0; i < r.grid_cosine.rows(); ++i)
    for (long j = 0; j < r.grid_cosine.cols(); ++j) EXPECT_LE(r.grid_cosine(i, j), r.cosine + 1e-12);
  // The optimum is a stationary point in m2 (interior) and on the lower bound in m1.
  auto cos_at = [&](double m1, double m2) {
    return piezo::CosineAt(piezo::BuildPlant(D().spec, piezo::DesignMasses(D().spec, Eigen::Vector2d(m1, m2))),
                           D().desired, kOmega).cosine;
  };
  EXPECT_LE(cos_at(0, r.masses[1] + 1e-3), r.cosine + 1e-9);
  EXPECT_LE(cos_at(0, r.masses[1] - 1e-3), r.cosine + 1e-9);
  EXPECT_LE(cos_at(1e-3, r.masses[1]), r.cosine + 1e-9);
  // Table 8.3's masses on our geometry and desired shape.
  EXPECT_LT(cos_at(0.0706, 0.2), r.cosine);
}

TEST(PiezoDesign, ProjectionIsTheClosestPointOfPsi) {
  const piezo::SubspaceCosine c = piezo::CosineAt(D().plant, D().desired, kOmega);
  const VectorXd t = (D().plant.K - kOmega * kOmega * D().plant.M).lu().solve(D().plant.b);
  EXPECT_NEAR(std::abs(t.dot(D().desired)) / t.norm(), c.cosine, 1e-12);
  EXPECT_NEAR(c.projected.norm(), c.cosine, 1e-12);  // ‖u_p‖ = cos for a unit u
}

TEST(PiezoLoop, AssignedPoleStateFeedbackAndWithObserver) {
  const piezo::ActiveAssignment a = piezo::AssignPole(D().plant, D().desired, kOmega, 0.01, 0.25, 3);
  ASSERT_TRUE(a.ok) << a.message;
  EXPECT_LT(a.residual, 1e-8);
  bool found = false;
  for (long i = 0; i < a.reduced_closed_loop.size(); ++i) found |= std::abs(a.reduced_closed_loop[i] - a.target) < 1e-6 * kOmega;
  EXPECT_TRUE(found);
  const piezo::ObserverOptions oo;
  const piezo::ModalObserver obs = piezo::DesignObserver(D().plant, oo);
  ASSERT_TRUE(obs.ok) << obs.message;
  EXPECT_LT(obs.riccati.residual, 1e-9);
  for (long i = 0; i < obs.poles.size(); ++i) {
    EXPECT_LT(obs.poles[i].real(), 0.0);
    EXPECT_LT(std::abs(obs.poles[i]) * oo.h, 2.78);  // inside RK4's stability region at 1 ms
  }
  const piezo::SampledLoop loop = piezo::BuildSampledLoop(D().plant, obs, a.f, a.g, 1e-3, true);
  double max_re = -INFINITY;
  std::complex<double> nearest = loop.poles[0];
  for (long i = 0; i < loop.poles.size(); ++i) {
    max_re = std::max(max_re, loop.poles[i].real());
    if (std::abs(loop.poles[i] - a.target) < std::abs(nearest - a.target)) nearest = loop.poles[i];
  }
  EXPECT_LT(max_re, 0.0);  // stable with the observer in the loop
  // The observer's 3-mode model is not the plant (observation spill-over of modes 4-16 through
  // L): the pole assigned at 50 Hz sits at 49.15 Hz in the sampled loop (q = 3e-5).
  EXPECT_NEAR(std::abs(nearest) / (2 * M_PI), 50.0, 1.0);
  EXPECT_NEAR(std::abs(nearest) / (2 * M_PI), 49.15, 0.02);
}

TEST(PiezoLoop, RiccatiSolverOnAKnownCase) {
  // Scalar ẋ = −x + w, y = x: 2p·(−1) + W − p²/R = 0 → p = R(−1 + sqrt(1 + W/R)).
  Eigen::MatrixXd A(1, 1), C(1, 1), W(1, 1), R(1, 1);
  A << -1;
  C << 1;
  W << 3;
  R << 1;
  const piezo::RiccatiResult r = piezo::SolveFilterRiccati(A, C, W, R);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.P(0, 0), 1.0, 1e-12);
  A << 1;
  EXPECT_FALSE(piezo::SolveFilterRiccati(A, C, W, R).ok);
}

TEST(PiezoLoop, ObserverErrorDecaysAndStaysSmallUnderExcitation) {
  const piezo::ActiveAssignment a = piezo::AssignPole(D().plant, D().desired, kOmega, 0.01, 0.25, 3);
  ASSERT_TRUE(a.ok) << a.message;
  const piezo::ObserverOptions oo;
  const piezo::ModalObserver obs = piezo::DesignObserver(D().plant, oo);
  ASSERT_TRUE(obs.ok);
  piezo::SimulationOptions so;
  so.duration = 0.5;
  so.excitation_amplitude = 0;  // the initial error alone: plant in its first mode (1 mm tip), observer at 0
  so.noise = false;
  const piezo::Simulation on = piezo::Simulate(D().plant, obs, a.f, a.g, oo, so);
  ASSERT_EQ(on.t.size(), 501u);
  EXPECT_LT(on.error_decay, 0.01);
  so.control = false;
  EXPECT_LT(piezo::Simulate(D().plant, obs, a.f, a.g, oo, so).error_decay, 0.05);
  // Under base excitation with sensor noise: 16 % RMS in the retained modes (energy norm), the
  // same at 1 and 10 m/s² (so not the noise: the modes the observer truncates, seen by both
  // sensors). A smaller q trusts the model more: 8 % at q = 1e-5.
  so = {};
  so.duration = 0.5;
  const piezo::Simulation ex = piezo::Simulate(D().plant, obs, a.f, a.g, oo, so);
  EXPECT_NEAR(ex.observer_error_rms, 0.161, 0.01);
  for (double v : ex.voltage) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace ew
