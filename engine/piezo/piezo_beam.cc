#include "piezo/piezo_beam.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.h"
#include "hybrid/allowable_subspace.h"
#include "optim/solver.h"

namespace ew::piezo {

namespace {

constexpr double kTwoPi = 6.283185307179586;

bool Clamped(const structure::BeamModel& b, int node) {
  for (const auto& s : b.supports)
    if (s.node == node && s.kind != structure::BeamSupport::kFree) return true;
  return false;
}

}  // namespace

void PiezoBeamSpec::Validate(const std::string& prefix) const {
  beam.Validate(prefix + ".model");
  const int nodes = beam.nodes();
  if (beam.supports.size() != 1 || beam.supports[0].node != 0 ||
      beam.supports[0].kind != structure::BeamSupport::kClamped)
    throw InputError(prefix + ".model.supports", "one clamped support at node 0 (the slip table, figure 8.1)",
                     std::to_string(beam.supports.size()) + " support(s)");
  if (patch_element < 0 || patch_element >= static_cast<int>(beam.elements.size()))
    throw InputError(prefix + ".patch_element", "an element 1.." + std::to_string(beam.elements.size()),
                     std::to_string(patch_element + 1));
  if (!(torque_gain > 0) || !std::isfinite(torque_gain))
    throw InputError(prefix + ".torque_gain", "a positive gain [N m/V]", std::to_string(torque_gain));
  if (!(alpha >= 0) || !(beta >= 0) || !std::isfinite(alpha) || !std::isfinite(beta))
    throw InputError(prefix + ".rayleigh", "alpha >= 0 and beta >= 0", std::to_string(alpha) + ", " + std::to_string(beta));
  for (size_t j = 0; j < mass_nodes.size(); ++j) {
    const std::string f = prefix + ".mass_nodes[" + std::to_string(j) + "]";
    if (mass_nodes[j] < 0 || mass_nodes[j] >= nodes)
      throw InputError(f, "a node 0.." + std::to_string(nodes - 1), std::to_string(mass_nodes[j]));
    if (Clamped(beam, mass_nodes[j])) throw InputError(f, "a mass on a free node", "the clamped node " + std::to_string(mass_nodes[j]));
  }
  double L = 0;
  for (const auto& e : beam.elements) L += e.length;
  if (!(gauge_from_free_end >= 0 && gauge_from_free_end <= L))
    throw InputError(prefix + ".gauge_from_free_end", "a distance in [0, " + std::to_string(L) + "] m",
                     std::to_string(gauge_from_free_end));
  if (velocity_node < 0 || velocity_node >= nodes)
    throw InputError(prefix + ".velocity_node", "a node 0.." + std::to_string(nodes - 1), std::to_string(velocity_node));
  if (Clamped(beam, velocity_node))
    throw InputError(prefix + ".velocity_node", "a free node (the clamped node does not move)", std::to_string(velocity_node));
}

std::vector<AddedMass> DesignMasses(const PiezoBeamSpec& spec, const VectorXd& masses) {
  std::vector<AddedMass> a;
  for (size_t j = 0; j < spec.mass_nodes.size() && static_cast<long>(j) < masses.size(); ++j)
    a.push_back({spec.mass_nodes[j], masses[static_cast<long>(j)], 0.0});
  return a;
}

PiezoPlant BuildPlant(const PiezoBeamSpec& spec, const std::vector<AddedMass>& added) {
  structure::BeamModel beam = spec.beam;
  for (const auto& m : added) {
    if (m.node < 1 || m.node >= beam.nodes()) throw InputError("masses.node", "a free node", std::to_string(m.node));
    beam.masses.push_back({m.node, m.mass, m.rotational_inertia});
  }
  const structure::AssembledModel a = structure::AssembleBeam(beam);
  PiezoPlant p;
  p.M = MatrixXd(a.M);
  p.K = MatrixXd(a.K);
  const long n = p.M.rows();
  // The free numbering of a beam clamped at node 0 is z_1, θ_1, …: W() and Theta() rely on it.
  for (int node = 1; node < beam.nodes(); ++node)
    if (a.FreeIndex(2L * node) != PiezoPlant::W(node) || a.FreeIndex(2L * node + 1) != PiezoPlant::Theta(node))
      throw InputError("model", "free dofs numbered z_1, theta_1, ... from the clamp", "another numbering");
  p.C = spec.alpha * p.M + spec.beta * p.K;
  const int ea = spec.patch_element, eb = spec.patch_element + 1;  // patch element's end nodes
  p.b = VectorXd::Zero(n);
  if (ea >= 1) p.b[PiezoPlant::Theta(ea)] -= spec.torque_gain;
  p.b[PiezoPlant::Theta(eb)] += spec.torque_gain;
  VectorXd S = VectorXd::Zero(n);
  for (int node = 1; node < beam.nodes(); ++node) S[PiezoPlant::W(node)] = 1.0;
  p.MS = p.M * S;
  p.node_x.assign(1, 0.0);
  for (const auto& e : beam.elements) p.node_x.push_back(p.node_x.back() + e.length);
  const double L = p.node_x.back();
  const double xg = L - spec.gauge_from_free_end;
  int e = 0;
  while (e + 1 < static_cast<int>(beam.elements.size()) && xg > p.node_x[e + 1]) ++e;
  p.gauge_element = e;
  p.gauge_s = std::clamp(xg - p.node_x[e], 0.0, beam.elements[e].length);
  const double l = beam.elements[e].length, s = p.gauge_s;
  // (8.7): the Hermite shape functions' second derivatives at s, on (z_i, θ_i, z_i+1, θ_i+1).
  const double row[4] = {-6 / (l * l) + 12 * s / (l * l * l), -4 / l + 6 * s / (l * l), 6 / (l * l) - 12 * s / (l * l * l),
                         -2 / l + 6 * s / (l * l)};
  p.c_curv = VectorXd::Zero(n);
  for (int k = 0; k < 4; ++k) {
    const int node = e + k / 2;
    if (node == 0) continue;  // clamped
    p.c_curv[k % 2 == 0 ? PiezoPlant::W(node) : PiezoPlant::Theta(node)] += row[k];
  }
  p.c_vel = VectorXd::Zero(n);
  p.c_vel[PiezoPlant::W(spec.velocity_node)] = 1.0;
  return p;
}

Modes UndampedModes(const MatrixXd& M, const MatrixXd& K) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(K, M);
  Modes m;
  m.hz = es.eigenvalues().cwiseMax(0.0).cwiseSqrt() / kTwoPi;
  m.phi = es.eigenvectors();  // Φᵀ M Φ = I
  return m;
}

VectorXd ConfinedDesiredShape(const PiezoBeamSpec& spec, int still_node, double* sub_beam_hz) {
  const int nodes = spec.beam.nodes();
  if (still_node < 0 || still_node > nodes - 2)
    throw InputError("desired.still_up_to_node", "a node 0.." + std::to_string(nodes - 2), std::to_string(still_node));
  structure::BeamModel sub;
  sub.elements.assign(spec.beam.elements.begin() + still_node, spec.beam.elements.end());
  sub.supports = {{0, structure::BeamSupport::kClamped}};
  const structure::AssembledModel a = structure::AssembleBeam(sub);
  const Modes m = UndampedModes(MatrixXd(a.M), MatrixXd(a.K));
  if (sub_beam_hz) *sub_beam_hz = m.hz[0];
  VectorXd u = VectorXd::Zero(2L * (nodes - 1));
  u.tail(m.phi.rows()) = m.phi.col(0);
  if (u[PiezoPlant::W(nodes - 1)] < 0) u = -u;
  return u / u.norm();
}

SubspaceCosine CosineAt(const PiezoPlant& plant, const VectorXd& desired, double omega) {
  Eigen::MatrixXd Q;
  try {
    Q = hybrid::AllowableBasis(plant.M, plant.K, plant.b, omega);
  } catch (const InputError&) {  // ω is an eigenfrequency: the limit of Ψ is the mode itself
    Q = hybrid::AllowableBasis(plant.M, plant.K, plant.b, omega * (1 + 1e-9));
  }
  const hybrid::Projection pr = hybrid::ProjectOnto(Q, desired, "desired");
  return {pr.cosine, pr.projected};
}

MassDesignResult DesignAddedMasses(const PiezoBeamSpec& spec, const VectorXd& desired, double omega,
                                   const MassDesignOptions& o, const std::string& prefix) {
  spec.Validate(prefix);
  const long n = 2L * (spec.beam.nodes() - 1);
  if (desired.size() != n)
    throw InputError(prefix + ".desired", "a vector of length " + std::to_string(n) + " (z, theta of nodes 1.." +
                                              std::to_string(spec.beam.nodes() - 1) + ")",
                     "length " + std::to_string(desired.size()));
  if (!desired.allFinite() || desired.norm() == 0)
    throw InputError(prefix + ".desired", "a finite, non-zero vector", "a zero or non-finite vector");
  if (!(o.lower >= 0) || !(o.lower <= o.upper) || !std::isfinite(o.upper))
    throw InputError(prefix + ".mass_bounds", "[lower, upper] with 0 <= lower <= upper",
                     "[" + optim::FormatNumber(o.lower) + ", " + optim::FormatNumber(o.upper) + "]");
  if (o.grid < 2) throw InputError(prefix + ".grid", "at least 2 points per mass", std::to_string(o.grid));
  if (spec.mass_nodes.size() != 2)
    throw InputError(prefix + ".mass_nodes", "two nodes (m1, m2 of Table 8.3)", std::to_string(spec.mass_nodes.size()) + " nodes");
  if (!(omega > 0)) throw InputError(prefix + ".frequency_hz", "a positive frequency", optim::FormatNumber(omega / kTwoPi));

  MassDesignResult r;
  auto cosine = [&](const VectorXd& m) { return CosineAt(BuildPlant(spec, DesignMasses(spec, m)), desired, omega); };
  {
    const SubspaceCosine c0 = cosine(VectorXd::Zero(2));
    r.cosine_active_only = c0.cosine;
    r.projected_active_only = c0.projected;
  }
  // Grid over the box: the cosine has several local maxima (it passes through 1/‖t‖ → mode-shape
  // limits wherever ω becomes an eigenfrequency), so a local solve alone depends on its start.
  r.grid_values = VectorXd::LinSpaced(o.grid, o.lower, o.upper);
  r.grid_cosine.resize(o.grid, o.grid);
  VectorXd best = VectorXd::Zero(2);
  double best_cos = -1;
  for (int i = 0; i < o.grid; ++i)
    for (int j = 0; j < o.grid; ++j) {
      const VectorXd m = Eigen::Vector2d(r.grid_values[i], r.grid_values[j]);
      const double c = cosine(m).cosine;
      r.grid_cosine(i, j) = c;
      if (c > best_cos) best_cos = c, best = m;
    }
  optim::Problem prob;
  prob.AddVariable("m1", o.lower, o.upper);
  prob.AddVariable("m2", o.lower, o.upper);
  // Clamped: a backend may evaluate a hair outside the bounds (Ipopt's bound relaxation), and a
  // negative lumped mass is refused by the beam model.
  prob.AddCost("-cos", [&](const optim::Vec& x) { return -cosine(x.cwiseMax(o.lower).cwiseMin(o.upper)).cosine; });
  std::unique_ptr<optim::Solver> solver;
  std::string why;
  if (o.solver == "auto") solver = optim::ChooseSolver(prob, &why);
  else solver = optim::FindSolver(o.solver);
  if (!solver || !solver->available()) {
    r.message = "no optimization backend for the mass design: " +
                (solver ? solver->unavailable_reason() : why.empty() ? "unknown solver \"" + o.solver + "\"" : why);
    return r;
  }
  optim::SolveOptions so;
  so.tolerance = 1e-10;
  so.max_iterations = 500;
  const optim::Result res = solver->Solve(prob, best, so);
  r.solver_report = res.BriefReport();
  VectorXd x = best;
  // The local solve refines the grid point; a backend that stops early keeps the grid's best.
  if (res.x.size() == 2 && res.x.allFinite() && -res.cost >= best_cos) x = res.x.cwiseMax(o.lower).cwiseMin(o.upper);
  const SubspaceCosine c = cosine(x);
  r.masses = x;
  r.cosine = c.cosine;
  r.projected = c.projected;
  const double tol = 1e-6 * std::max(1e-3, o.upper - o.lower);
  for (long j = 0; j < 2; ++j) {
    r.at_upper += x[j] >= o.upper - tol;
    r.at_lower += x[j] <= o.lower + tol;
  }
  r.ok = true;
  r.message = "m1 = " + optim::FormatNumber(1e3 * x[0]) + " g, m2 = " + optim::FormatNumber(1e3 * x[1]) +
              " g, cos = " + optim::FormatNumber(r.cosine) + " (active only " + optim::FormatNumber(r.cosine_active_only) +
              "); " + r.solver_report;
  return r;
}

ActiveAssignment AssignPole(const PiezoPlant& plant, const VectorXd& desired, double omega, double zeta,
                            double free_alpha, int modes) {
  ActiveAssignment a;
  if (modes < 1 || modes > plant.dofs())
    throw InputError("observer.modes", "1.." + std::to_string(plant.dofs()), std::to_string(modes));
  a.target = omega * std::complex<double>(-zeta, std::sqrt(std::max(0.0, 1 - zeta * zeta)));
  const Modes m = UndampedModes(plant.M, plant.K);
  const MatrixXd phi = m.phi.leftCols(modes);
  poles::SecondOrderSystem sys{MatrixXd::Identity(modes, modes), phi.transpose() * plant.C * phi,
                               phi.transpose() * plant.K * phi, phi.transpose() * plant.b};
  poles::CVec targets(2);
  targets << a.target, std::conj(a.target);
  poles::RegionSpec region;
  region.parts.push_back(poles::LmiRegion::HalfPlane(free_alpha));
  const poles::PlacementResult pr = poles::PlacePoles(sys, targets, region, {}, "active");
  a.ok = pr.ok;
  a.message = pr.message;
  if (!pr.ok) return a;
  a.f = plant.M * phi * pr.f;
  a.g = plant.M * phi * pr.g;
  a.reduced_closed_loop = pr.closed_loop;
  a.residual = pr.assigned_residual_max;
  // The full model (2N states) under the same feedback: u = −fᵀu̇ − gᵀu.
  const long n = plant.dofs();
  const Eigen::PartialPivLU<MatrixXd> lu(plant.M);
  MatrixXd A = MatrixXd::Zero(2 * n, 2 * n);
  A.topLeftCorner(n, n) = -lu.solve(plant.C + plant.b * a.f.transpose());
  A.topRightCorner(n, n) = -lu.solve(plant.K + plant.b * a.g.transpose());
  A.bottomLeftCorner(n, n).setIdentity();
  a.closed_loop = poles::BalancedEigenvalues(A);
  a.max_real = -std::numeric_limits<double>::infinity();
  for (long i = 0; i < a.closed_loop.size(); ++i) a.max_real = std::max(a.max_real, a.closed_loop[i].real());
  const Eigen::VectorXcd t = phi.cast<std::complex<double>>() * poles::ReceptanceTimesB(sys, a.target);
  a.eigenvector = t / t.norm();
  a.cosine = std::abs(a.eigenvector.dot(desired.cast<std::complex<double>>())) / desired.norm();
  return a;
}

std::pair<std::vector<double>, std::vector<double>> DeflectionCurve(const PiezoPlant& plant, const VectorXd& u,
                                                                    int per_element) {
  std::vector<double> xs, zs;
  const int elements = static_cast<int>(plant.node_x.size()) - 1;
  auto dof = [&](int node, int k) { return node == 0 ? 0.0 : u[k == 0 ? PiezoPlant::W(node) : PiezoPlant::Theta(node)]; };
  for (int e = 0; e < elements; ++e) {
    const double l = plant.node_x[e + 1] - plant.node_x[e];
    for (int k = (e == 0 ? 0 : 1); k <= per_element; ++k) {
      const double xi = static_cast<double>(k) / per_element;
      const double N1 = 1 - 3 * xi * xi + 2 * xi * xi * xi, N2 = l * (xi - 2 * xi * xi + xi * xi * xi);
      const double N3 = 3 * xi * xi - 2 * xi * xi * xi, N4 = l * (-xi * xi + xi * xi * xi);
      xs.push_back(plant.node_x[e] + xi * l);
      zs.push_back(N1 * dof(e, 0) + N2 * dof(e, 1) + N3 * dof(e + 1, 0) + N4 * dof(e + 1, 1));
    }
  }
  return {xs, zs};
}

}  // namespace ew::piezo
