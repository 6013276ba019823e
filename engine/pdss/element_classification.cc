#include "pdss/element_classification.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.h"

namespace ew::pdss {

std::string ClassificationOptions::Validate() const {
  if (!(std::isfinite(sigma_tolerance) && sigma_tolerance >= 0))
    return "sigma_tolerance: expected a finite number >= 0";
  if (!(std::isfinite(zero_tolerance) && zero_tolerance >= 0))
    return "zero_tolerance: expected a finite number >= 0";
  return {};
}

namespace {

Eigen::MatrixXd Augmented(const lti::StateSpace& s) {
  const long n = s.states(), m = s.inputs(), p = s.outputs();
  Eigen::MatrixXd q(n + p, n + m);
  q << s.A, s.B, s.C, s.D;
  return q;
}

// Numbers (1-based, column-major) of the varying entries inside the block at (r0, c0) of size
// rows × cols.
std::vector<long> BlockNumbers(const ElementClassification& e, long r0, long c0, long rows,
                               long cols) {
  std::vector<long> out;
  for (long j = 0; j < cols; ++j)
    for (long i = 0; i < rows; ++i)
      if (e.Kind(r0 + i, c0 + j) == ElementKind::kVarying) out.push_back(1 + i + rows * j);
  return out;
}

}  // namespace

std::vector<long> ElementClassification::VaryingA() const {
  return BlockNumbers(*this, 0, 0, states, states);
}
std::vector<long> ElementClassification::VaryingB() const {
  return BlockNumbers(*this, 0, states, states, inputs);
}
std::vector<long> ElementClassification::VaryingC() const {
  return BlockNumbers(*this, states, 0, outputs, states);
}

std::vector<std::pair<long, long>> ElementClassification::Varying() const {
  std::vector<std::pair<long, long>> out;
  for (long j = 0; j < states + inputs; ++j)
    for (long i = 0; i < states + outputs; ++i)
      if (Kind(i, j) == ElementKind::kVarying) out.emplace_back(i, j);
  return out;
}

std::string ElementClassification::MaskText() const {
  const long rows = states + outputs, cols = states + inputs;
  std::vector<std::vector<std::string>> cell(rows, std::vector<std::string>(cols));
  std::vector<size_t> width(cols, 1);
  for (long j = 0; j < cols; ++j)
    for (long i = 0; i < rows; ++i) {
      std::ostringstream c;
      switch (Kind(i, j)) {
        case ElementKind::kVarying:
          c << "*";
          break;
        case ElementKind::kZero:
          c << "0";
          break;
        case ElementKind::kFixed:
          c << fixed_value(i, j);
          break;
      }
      cell[i][j] = c.str();
      width[j] = std::max(width[j], cell[i][j].size());
    }
  // Each column right-aligned in its width; " |" between A and B, "-+-" in the line under A, B.
  auto pad = [](const std::string& x, size_t w) { return std::string(w - x.size(), ' ') + x; };
  std::ostringstream os;
  for (long i = 0; i < rows; ++i) {
    if (i == states && outputs > 0) {
      for (long j = 0; j < cols; ++j)
        os << (j == states ? "-+-" : j ? "-" : "") << std::string(width[j], '-');
      os << "\n";
    }
    for (long j = 0; j < cols; ++j)
      os << (j == states ? " | " : j ? " " : "") << pad(cell[i][j], width[j]);
    os << "\n";
  }
  return os.str();
}

ElementClassification ClassifyElements(const std::vector<lti::StateSpace>& samples,
                                       const ClassificationOptions& options) {
  if (std::string why = options.Validate(); !why.empty()) throw InputError("classification", why);
  if (samples.size() < 2)
    throw InputError("samples", "at least 2 local models", std::to_string(samples.size()));
  ElementClassification e;
  e.states = samples[0].states();
  e.inputs = samples[0].inputs();
  e.outputs = samples[0].outputs();
  const long rows = e.states + e.outputs, cols = e.states + e.inputs;
  std::vector<Eigen::MatrixXd> q;
  for (size_t k = 0; k < samples.size(); ++k) {
    const auto& s = samples[k];
    if (s.states() != e.states || s.inputs() != e.inputs || s.outputs() != e.outputs)
      throw InputError("samples[" + std::to_string(k) + "]",
                       "a model of the shape of sample 0 (" + std::to_string(e.states) +
                           " states, " + std::to_string(e.inputs) + " inputs, " +
                           std::to_string(e.outputs) + " outputs)",
                       std::to_string(s.states()) + " states, " + std::to_string(s.inputs()) +
                           " inputs, " + std::to_string(s.outputs()) + " outputs");
    q.push_back(Augmented(s));
  }
  const double N = static_cast<double>(q.size());
  e.mean = Eigen::MatrixXd::Zero(rows, cols);
  for (const auto& x : q) e.mean += x / N;
  e.stddev = Eigen::MatrixXd::Zero(rows, cols);
  for (const auto& x : q) e.stddev += (x - e.mean).cwiseAbs2();
  e.stddev = (e.stddev / (N - 1.0)).cwiseSqrt();
  // Largest |entry| of each block over all samples (for the relative zero test).
  Eigen::MatrixXd block_scale(rows, cols);
  {
    const long r[2] = {0, e.states}, nr[2] = {e.states, e.outputs};
    const long c[2] = {0, e.states}, nc[2] = {e.states, e.inputs};
    for (int bi = 0; bi < 2; ++bi)
      for (int bj = 0; bj < 2; ++bj) {
        double mx = 0.0;
        for (const auto& x : q)
          if (nr[bi] > 0 && nc[bj] > 0)
            mx = std::max(mx, x.block(r[bi], c[bj], nr[bi], nc[bj]).cwiseAbs().maxCoeff());
        if (nr[bi] > 0 && nc[bj] > 0)
          block_scale.block(r[bi], c[bj], nr[bi], nc[bj]).setConstant(mx);
      }
  }
  e.fixed_value = Eigen::MatrixXd::Zero(rows, cols);
  e.kind.assign(rows * cols, ElementKind::kVarying);
  for (long j = 0; j < cols; ++j)
    for (long i = 0; i < rows; ++i) {
      const double mu = e.mean(i, j), sd = e.stddev(i, j);
      const double sigma_tol =
          options.relative ? options.sigma_tolerance * std::fabs(mu) : options.sigma_tolerance;
      const double zero_tol =
          options.relative ? options.zero_tolerance * block_scale(i, j) : options.zero_tolerance;
      ElementKind& k = e.kind[i + rows * j];
      if (std::fabs(mu) < zero_tol || (mu == 0.0 && sd == 0.0)) {
        k = ElementKind::kZero;
      } else if (sd < sigma_tol || sd == 0.0) {  // σ = 0: constant, also for the relative test
        k = ElementKind::kFixed;
        e.fixed_value(i, j) = mu;
      }
    }
  return e;
}

}  // namespace ew::pdss
