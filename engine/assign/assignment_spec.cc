#include "assign/assignment_spec.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/input_error.h"
#include "optim/problem.h"

namespace ew::assign {

namespace {

using optim::FormatNumber;

std::string Shape(const Eigen::MatrixXd& A) {
  return std::to_string(A.rows()) + " x " + std::to_string(A.cols());
}

// Symmetric to rounding: |A − Aᵀ| ≤ 1e-12 · max|A| (topology matrices are exact in practice).
bool Symmetric(const Eigen::MatrixXd& A) {
  const double scale = A.cwiseAbs().maxCoeff();
  return (A - A.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale;
}

void CheckSquareSymmetric(const Eigen::MatrixXd& A, int n, const std::string& path) {
  if (A.rows() != n || A.cols() != n)
    throw InputError(path, "a " + std::to_string(n) + " x " + std::to_string(n) + " matrix", Shape(A));
  if (!A.allFinite()) throw InputError(path, "finite entries", "a NaN or infinite entry");
  if (!Symmetric(A)) throw InputError(path, "a symmetric matrix", "an unsymmetric one");
}

void CheckBounds(double lo, double hi, const std::string& path) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw InputError(path, "finite bounds [lower, upper] (the McCormick envelopes of eq. (2.6) need them)",
                     "[" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
  if (lo > hi)
    throw InputError(path, "lower <= upper", "[" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
}

}  // namespace

std::string AssignmentSpec::DofName(int j) const {
  if (j >= 0 && j < static_cast<int>(dof_names.size()) && !dof_names[j].empty()) return dof_names[j];
  return "dof " + std::to_string(j);
}

void AssignmentSpec::Validate(const std::string& prefix) const {
  const int n = dofs();
  if (n == 0) throw InputError(prefix + ".M", "a non-empty base system", "0 dofs");
  CheckSquareSymmetric(M, n, prefix + ".M");
  CheckSquareSymmetric(K, n, prefix + ".K");
  if (!dof_names.empty() && static_cast<int>(dof_names.size()) != n)
    throw InputError(prefix + ".dof_names", std::to_string(n) + " names", std::to_string(dof_names.size()));
  if (parameters.empty()) throw InputError(prefix + ".parameters", "at least one modifiable parameter", "none");
  std::map<std::string, int> names;
  for (size_t r = 0; r < parameters.size(); ++r) {
    const ModificationParameter& p = parameters[r];
    const std::string path = prefix + ".parameters[" + std::to_string(r) + "]";
    if (p.name.empty()) throw InputError(path + ".name", "a name", "an empty string");
    if (!names.emplace(p.name, static_cast<int>(r)).second)
      throw InputError(path + ".name", "a name used once", "\"" + p.name + "\" again");
    CheckBounds(p.lower, p.upper, path + ".bounds");
    if (p.dM.size() > 0) CheckSquareSymmetric(p.dM, n, path + ".dM");
    if (p.dK.size() > 0) CheckSquareSymmetric(p.dK, n, path + ".dK");
    if (p.dM.size() == 0 && p.dK.size() == 0)
      throw InputError(path, "a mass or stiffness topology (dM or dK)", "neither");
  }
  if (targets.empty()) throw InputError(prefix + ".targets", "at least one desired eigenpair", "none");
  for (size_t h = 0; h < targets.size(); ++h) {
    const TargetSpec& t = targets[h];
    const std::string path = prefix + ".targets[" + std::to_string(h) + "]";
    if (!(t.frequency_hz > 0) || !std::isfinite(t.frequency_hz))
      throw InputError(path + ".frequency_hz", "a positive frequency in Hz", FormatNumber(t.frequency_hz));
    if (!(t.weight > 0) || !std::isfinite(t.weight))
      throw InputError(path + ".weight", "a positive weight", FormatNumber(t.weight));
    if (static_cast<int>(t.entries.size()) != n)
      throw InputError(path + ".entries", std::to_string(n) + " entries (one per dof)",
                       std::to_string(t.entries.size()));
    bool normalized = false;
    std::map<std::string, int> shared;
    for (int j = 0; j < n; ++j) {
      const EntrySpec& e = t.entries[j];
      const std::string ep = path + ".entries[" + std::to_string(j) + "]";
      if (e.prescribed) {
        if (!std::isfinite(e.value)) throw InputError(ep, "a finite value", FormatNumber(e.value));
        normalized = normalized || e.value != 0.0;
        continue;
      }
      CheckBounds(e.lower, e.upper, ep + ".bounds");
      if (e.shared.empty()) continue;
      auto [it, fresh] = shared.emplace(e.shared, j);
      const EntrySpec& first = t.entries[it->second];
      if (!fresh && (first.lower != e.lower || first.upper != e.upper))
        throw InputError(ep + ".bounds", "the bounds of entry " + std::to_string(it->second) +
                         " that shares \"" + e.shared + "\"", "[" + FormatNumber(e.lower) + ", " +
                         FormatNumber(e.upper) + "]");
    }
    if (!normalized)
      throw InputError(path + ".entries", "at least one nonzero prescribed entry (otherwise u = 0 solves eq. (2.2))",
                       "none");
  }
  for (size_t c = 0; c < constraints.size(); ++c) {
    const LinearConstraintSpec& lc = constraints[c];
    const std::string path = prefix + ".constraints[" + std::to_string(c) + "]";
    if (lc.terms.empty()) throw InputError(path + ".terms", "at least one term", "none");
    if (!(lc.lower <= lc.upper))
      throw InputError(path, "lower <= upper", "[" + FormatNumber(lc.lower) + ", " + FormatNumber(lc.upper) + "]");
    for (size_t k = 0; k < lc.terms.size(); ++k) {
      const ConstraintTerm& term = lc.terms[k];
      const std::string tp = path + ".terms[" + std::to_string(k) + "]";
      if (term.parameter >= 0) {
        if (term.parameter >= static_cast<int>(parameters.size()))
          throw InputError(tp, "a parameter index below " + std::to_string(parameters.size()),
                           std::to_string(term.parameter));
        continue;
      }
      if (term.target < 0 || term.target >= static_cast<int>(targets.size()) || term.entry < 0 || term.entry >= n)
        throw InputError(tp, "a parameter or an entry (target, entry) of a desired eigenvector",
                         "(" + std::to_string(term.target) + ", " + std::to_string(term.entry) + ")");
      if (targets[term.target].entries[term.entry].prescribed)
        throw InputError(tp, "an unknown entry", "a prescribed one");
    }
  }
  if (!(regularization.gamma >= 0) || !std::isfinite(regularization.gamma))
    throw InputError(prefix + ".regularization.gamma", "a non-negative number", FormatNumber(regularization.gamma));
  for (size_t k = 0; k < regularization.parameters.size(); ++k) {
    const std::string path = prefix + ".regularization.parameters[" + std::to_string(k) + "]";
    const int r = regularization.parameters[k];
    if (r < 0 || r >= static_cast<int>(parameters.size()))
      throw InputError(path, "a parameter", std::to_string(r));
    if (parameters[r].upper == 0.0)
      throw InputError(path, "a parameter with a nonzero upper bound (the penalty divides by it)", "upper bound 0");
  }
}

AssignmentSpec AssignmentSpec::Completed(const std::string& prefix) const {
  AssignmentSpec s = *this;
  for (size_t h = 0; h < s.targets.size(); ++h)
    for (size_t j = 0; j < s.targets[h].entries.size(); ++j) {
      EntrySpec& e = s.targets[h].entries[j];
      if (e.prescribed) continue;
      if (!(e.complete == e.complete))
        throw InputError(prefix + ".targets[" + std::to_string(h) + "].entries[" + std::to_string(j) + "]",
                         "a complete value for the complete assignment", "an unknown without one");
      e = EntrySpec::Prescribed(e.complete);
    }
  s.constraints.erase(std::remove_if(s.constraints.begin(), s.constraints.end(),
                                     [](const LinearConstraintSpec& c) {
                                       for (const auto& t : c.terms)
                                         if (t.parameter < 0) return true;
                                       return false;
                                     }),
                      s.constraints.end());
  return s;
}

SystemBuilder::SystemBuilder(Eigen::MatrixXd M, Eigen::MatrixXd K, std::vector<std::string> dof_names)
    : M_(std::move(M)), K_(std::move(K)), names_(std::move(dof_names)) {
  names_.resize(M_.rows());
}

void SystemBuilder::Grow(int n) {
  const int old = dofs();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n);
  M.topLeftCorner(old, old) = M_;
  K.topLeftCorner(old, old) = K_;
  M_.swap(M);
  K_.swap(K);
  names_.resize(n);
}

int SystemBuilder::AddComponent(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, const std::string& prefix) {
  const int first = dofs();
  Grow(first + static_cast<int>(M.rows()));
  M_.block(first, first, M.rows(), M.rows()) = M;
  K_.block(first, first, K.rows(), K.rows()) = K;
  for (int j = 0; j < M.rows(); ++j) names_[first + j] = prefix + std::to_string(j);
  return first;
}

int SystemBuilder::AddDof(const std::string& name) {
  Grow(dofs() + 1);
  names_.back() = name;
  return dofs() - 1;
}

int SystemBuilder::AddParameter(ModificationParameter p) {
  params_.push_back(std::move(p));
  built_.push_back(false);
  return static_cast<int>(params_.size()) - 1;
}

int SystemBuilder::AddMass(const std::string& name, int dof, double value,
                           std::optional<std::pair<double, double>> bounds) {
  if (dof < 0 || dof >= dofs()) throw InputError(name, "a dof below " + std::to_string(dofs()), std::to_string(dof));
  M_(dof, dof) += value;
  if (!bounds) return -1;
  ModificationParameter p;
  p.name = name;
  p.unit = "kg";
  p.original = value;
  p.lower = bounds->first;
  p.upper = bounds->second;
  p.dM = Eigen::MatrixXd::Zero(dofs(), dofs());
  p.dM(dof, dof) = 1.0;
  const int r = AddParameter(std::move(p));
  built_[r] = true;
  return r;
}

int SystemBuilder::AddSpring(const std::string& name, int i, int j, double value,
                             std::optional<std::pair<double, double>> bounds) {
  for (int d : {i, j})
    if (d < kGround || d >= dofs() || (d == kGround && i == j))
      throw InputError(name, "two different dofs (or a dof and the ground) below " + std::to_string(dofs()),
                       std::to_string(i) + ", " + std::to_string(j));
  Eigen::MatrixXd dK = Eigen::MatrixXd::Zero(dofs(), dofs());  // (e_i − e_j)(e_i − e_j)ᵀ
  for (int a : {i, j})
    for (int b : {i, j})
      if (a != kGround && b != kGround) dK(a, b) += (a == b ? 1.0 : -1.0);
  K_ += value * dK;
  if (!bounds) return -1;
  ModificationParameter p;
  p.name = name;
  p.unit = "N/m";
  p.original = value;
  p.lower = bounds->first;
  p.upper = bounds->second;
  p.dK = std::move(dK);
  const int r = AddParameter(std::move(p));
  built_[r] = true;
  return r;
}

AssignmentSpec SystemBuilder::Build() const {
  AssignmentSpec s;
  s.M = M_;
  s.K = K_;
  s.dof_names = names_;
  const int n = dofs();
  for (size_t r = 0; r < params_.size(); ++r) {
    ModificationParameter p = params_[r];
    for (Eigen::MatrixXd* A : {&p.dM, &p.dK}) {
      // Elements made here are padded to the dofs added after them; a user's matrix is checked
      // as given (Validate names a wrong size).
      if (!built_[r] || A->size() == 0 || A->rows() == n) continue;
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
      B.topLeftCorner(A->rows(), A->cols()) = *A;
      *A = std::move(B);
    }
    s.parameters.push_back(std::move(p));
  }
  return s;
}

}  // namespace ew::assign
