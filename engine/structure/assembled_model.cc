#include "structure/assembled_model.h"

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
