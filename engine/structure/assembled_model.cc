#include "structure/assembled_model.h"

#include <algorithm>
#include <utility>

namespace ew::structure {

void NumberFreeDofs(const std::vector<bool>& used, const std::vector<bool>& fixed,
                    AssembledModel& model) {
  const long n_full = static_cast<long>(used.size());
  model.full_to_free.assign(n_full, -1);
  model.free_dofs.clear();
  for (long d = 0; d < n_full; ++d) {
    if (!used[d] || fixed[d]) continue;
    model.full_to_free[d] = static_cast<long>(model.free_dofs.size());
    model.free_dofs.push_back(d);
  }
}

SparseMatrix AssembleIdenticalElements(long n, const std::vector<long>& element_dofs,
                                       const Eigen::MatrixXd& A, bool skip_zero_entries) {
  const long k = A.rows();
  const long elements = k > 0 ? static_cast<long>(element_dofs.size()) / k : 0;
  std::vector<std::pair<int, int>> local;  // (r, c) of the element matrix, column by column
  for (int c = 0; c < k; ++c)
    for (int r = 0; r < k; ++r)
      if (!skip_zero_entries || A(r, c) != 0.0) local.emplace_back(r, c);
  // Pattern: every column's rows with repetitions (counting sort), then sorted and unique.
  std::vector<int> start(n + 1, 0);
  for (long e = 0; e < elements; ++e) {
    const long* d = element_dofs.data() + e * k;
    for (const auto& [r, c] : local)
      if (d[r] >= 0 && d[c] >= 0) ++start[d[c] + 1];
  }
  for (long j = 0; j < n; ++j) start[j + 1] += start[j];
  std::vector<int> rows(start[n]);
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for (long e = 0; e < elements; ++e) {
      const long* d = element_dofs.data() + e * k;
      for (const auto& [r, c] : local)
        if (d[r] >= 0 && d[c] >= 0) rows[next[d[c]]++] = static_cast<int>(d[r]);
    }
  }
  SparseMatrix S(n, n);
  long nnz = 0;
  for (long j = 0; j < n; ++j) {
    auto first = rows.begin() + start[j], last = rows.begin() + start[j + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    start[j] = static_cast<int>(nnz);
    nnz = std::copy(first, last, rows.begin() + nnz) - rows.begin();
  }
  start[n] = static_cast<int>(nnz);
  S.resizeNonZeros(nnz);
  std::copy(start.begin(), start.end(), S.outerIndexPtr());
  std::copy(rows.begin(), rows.begin() + nnz, S.innerIndexPtr());
  double* values = S.valuePtr();
  std::fill(values, values + nnz, 0.0);
  const int* inner = S.innerIndexPtr();
  for (long e = 0; e < elements; ++e) {
    const long* d = element_dofs.data() + e * k;
    for (const auto& [r, c] : local) {
      if (d[r] < 0 || d[c] < 0) continue;
      const int* p = std::lower_bound(inner + start[d[c]], inner + start[d[c] + 1],
                                      static_cast<int>(d[r]));
      values[p - inner] += A(r, c);
    }
  }
  return S;
}

AssembledModel EliminateDofs(long n_full, const Triplets& K, const Triplets& M,
                             const std::vector<bool>& fixed, double mass) {
  std::vector<bool> used(n_full, false);
  for (const auto& t : M) used[t.row()] = true;
  for (const auto& t : K) used[t.row()] = true;
  AssembledModel out;
  out.mass = mass;
  NumberFreeDofs(used, fixed, out);
  auto reduce = [&](const Triplets& full) {
    Triplets kept;
    kept.reserve(full.size());
    for (const auto& t : full) {
      long r = out.full_to_free[t.row()], c = out.full_to_free[t.col()];
      if (r >= 0 && c >= 0) kept.emplace_back(static_cast<int>(r), static_cast<int>(c), t.value());
    }
    const long n = static_cast<long>(out.free_dofs.size());
    SparseMatrix S(n, n);
    S.setFromTriplets(kept.begin(), kept.end());  // sums duplicates
    S.makeCompressed();
    return S;
  };
  out.K = reduce(K);
  out.M = reduce(M);
  return out;
}

}  // namespace ew::structure
