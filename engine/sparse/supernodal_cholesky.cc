#include "sparse/supernodal_cholesky.h"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <new>

#if defined(__linux__) && !defined(__EMSCRIPTEN__)
#include <sys/mman.h>
#endif

namespace ew::sparse {

namespace {

/// Groups the pairs (key[e], value[e]) by key: start[k] … start[k + 1] − 1 index the values of
/// key k, in the order of e (a counting sort).
template <typename Value>
void GroupByKey(long n, const std::vector<int>& key, const std::vector<Value>& value,
                std::vector<int>& start, std::vector<Value>& grouped) {
  start.assign(n + 1, 0);
  for (int k : key) ++start[k + 1];
  for (long k = 0; k < n; ++k) start[k + 1] += start[k];
  grouped.resize(value.size());
  std::vector<int> next(start.begin(), start.end() - 1);
  for (size_t e = 0; e < key.size(); ++e) grouped[next[key[e]]++] = value[e];
}

/// Lower-triangle entries (row ≥ column) of A with both indices renumbered by `inverse`
/// (new index of original i = inverse[i]) and swapped into the lower triangle: the pairs
/// (high, low) and the position of each value in A.valuePtr().
void PermutedLowerEntries(const SparseMatrix& A, const std::vector<int>& inverse,
                          std::vector<int>& high, std::vector<int>& low, std::vector<long>& src) {
  high.clear();
  low.clear();
  src.clear();
  for (int c = 0; c < A.outerSize(); ++c)
    for (long p = A.outerIndexPtr()[c]; p < A.outerIndexPtr()[c + 1]; ++p) {
      const int r = A.innerIndexPtr()[p];
      if (r < c) continue;
      const int a = inverse[r], b = inverse[c];
      high.push_back(std::max(a, b));
      low.push_back(std::min(a, b));
      src.push_back(p);
    }
}

}  // namespace

void DoubleBuffer::Free::operator()(double* p) const { std::free(p); }

void DoubleBuffer::Allocate(long size) {
  data_.reset();
  size_ = size;
  const size_t bytes = static_cast<size_t>(std::max(size, 1L)) * sizeof(double);
#if defined(__linux__) && !defined(__EMSCRIPTEN__) && defined(MADV_HUGEPAGE)
  constexpr size_t kHuge = size_t{2} << 20;
  if (bytes >= kHuge) {
    const size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (p) {
      madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without it the kernel uses 4 KiB pages
      data_.reset(static_cast<double*>(p));
      return;
    }
  }
#endif
  data_.reset(static_cast<double*>(std::malloc(bytes)));
  if (!data_) throw std::bad_alloc();
}

std::string SupernodalOptions::Validate() const {
  if (relax_small < 1) return "relax_small: expected at least 1, got " + std::to_string(relax_small);
  if (relax_medium < relax_small)
    return "relax_medium: expected at least relax_small (" + std::to_string(relax_small) + "), got " +
           std::to_string(relax_medium);
  if (!(relax_medium_zeros >= 0 && relax_medium_zeros < 1))
    return "relax_medium_zeros: expected a fraction in [0, 1)";
  if (!(relax_zeros >= 0 && relax_zeros < 1)) return "relax_zeros: expected a fraction in [0, 1)";
  return {};
}

bool SupernodalCholesky::Analyze(const SparseMatrix& input, const std::vector<int>& ordering) {
  message_.clear();
  if (auto msg = options_.Validate(); !msg.empty()) {
    message_ = msg;
    return false;
  }
  if (input.rows() != input.cols()) {
    message_ = "expected a square matrix, got " + std::to_string(input.rows()) + " x " +
               std::to_string(input.cols());
    return false;
  }
  SparseMatrix compressed;
  const SparseMatrix& A = input.isCompressed() ? input : (compressed = input, compressed);
  const long n = A.rows();
  n_ = n;

  // Initial elimination order: the given one or AMD.
  std::vector<int> order;
  if (ordering.empty()) {
    SparseMatrix full = A.selfadjointView<Eigen::Lower>();
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse_perm;
    Eigen::AMDOrdering<int>()(full, inverse_perm);
    order.assign(inverse_perm.indices().data(), inverse_perm.indices().data() + n);
  } else {
    std::vector<bool> seen(n, false);
    bool valid = static_cast<long>(ordering.size()) == n;
    for (size_t i = 0; valid && i < ordering.size(); ++i) {
      valid = ordering[i] >= 0 && ordering[i] < n && !seen[ordering[i]];
      if (valid) seen[ordering[i]] = true;
    }
    if (!valid) {
      message_ = "ordering: expected a permutation of 0 ... " + std::to_string(n - 1);
      return false;
    }
    order = ordering;
  }
  std::vector<int> inverse(n);
  for (long k = 0; k < n; ++k) inverse[order[k]] = static_cast<int>(k);

  // Elimination tree and column counts of L (diagonal included) in the initial order. Row k of
  // the permuted lower triangle lists the columns j < k with A(k, j) ≠ 0.
  std::vector<int> high, low, row_start, row_cols;
  std::vector<long> src;
  PermutedLowerEntries(A, inverse, high, low, src);
  nnz_lower_ = static_cast<long>(src.size());
  GroupByKey(n, high, low, row_start, row_cols);
  std::vector<int> parent(n, -1), ancestor(n, -1), count(n, 0), flag(n, -1);
  for (long k = 0; k < n; ++k) {
    for (int e = row_start[k]; e < row_start[k + 1]; ++e)
      for (int i = row_cols[e]; i != -1 && i < k;) {  // path-compressed climb (Liu)
        const int next = ancestor[i];
        ancestor[i] = static_cast<int>(k);
        if (next == -1) parent[i] = static_cast<int>(k);
        i = next;
      }
    flag[k] = static_cast<int>(k);
    ++count[k];
    for (int e = row_start[k]; e < row_start[k + 1]; ++e)  // row subtree of k: L(k, i) ≠ 0
      for (int i = row_cols[e]; flag[i] != k; i = parent[i]) {
        ++count[i];
        flag[i] = static_cast<int>(k);
      }
  }

  // Postorder of the tree (children in increasing order): the same fill, and every subtree a
  // contiguous range of columns.
  std::vector<int> head(n, -1), next_sibling(n, -1), post;
  post.reserve(n);
  for (long j = n - 1; j >= 0; --j)
    if (parent[j] != -1) {
      next_sibling[j] = head[parent[j]];
      head[parent[j]] = static_cast<int>(j);
    }
  std::vector<int> stack;
  for (long root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(static_cast<int>(root));
    while (!stack.empty()) {
      const int v = stack.back();
      if (head[v] != -1) {  // descend into the first unvisited child
        const int c = head[v];
        head[v] = next_sibling[c];
        stack.push_back(c);
      } else {
        post.push_back(v);
        stack.pop_back();
      }
    }
  }
  std::vector<int> relabel(n), parent2(n), count2(n);
  perm_.resize(n);
  for (long k = 0; k < n; ++k) relabel[post[k]] = static_cast<int>(k);
  for (long k = 0; k < n; ++k) {
    perm_[k] = order[post[k]];
    parent2[k] = parent[post[k]] == -1 ? -1 : relabel[parent[post[k]]];
    count2[k] = count[post[k]];
  }
  for (long k = 0; k < n; ++k) inverse[perm_[k]] = static_cast<int>(k);
  PermutedLowerEntries(A, inverse, high, low, src);
  GroupByKey(n, low, high, lower_start_, lower_row_);
  GroupByKey(n, low, src, lower_start_, lower_src_);

  // Fundamental supernodes: j joins j − 1 when j − 1 is its only child and column j − 1 has
  // the structure of column j plus its own diagonal.
  std::vector<int> children(n, 0);
  for (long j = 0; j < n; ++j)
    if (parent2[j] != -1) ++children[parent2[j]];
  std::vector<int> fs_first, fs_of(n);
  for (long j = 0; j < n; ++j) {
    if (!(j > 0 && parent2[j - 1] == j && count2[j - 1] == count2[j] + 1 && children[j] == 1))
      fs_first.push_back(static_cast<int>(j));
    fs_of[j] = static_cast<int>(fs_first.size()) - 1;
  }
  const int num_fs = static_cast<int>(fs_first.size());
  fs_first.push_back(static_cast<int>(n));
  std::vector<int> fs_parent(num_fs);
  std::vector<double> fs_nonzeros(num_fs, 0.0);
  for (int s = 0; s < num_fs; ++s) {
    const int last = fs_first[s + 1] - 1;
    fs_parent[s] = parent2[last] == -1 ? -1 : fs_of[parent2[last]];
    for (int j = fs_first[s]; j <= last; ++j) fs_nonzeros[s] += count2[j];
  }

  // Relaxed amalgamation, from the roots down: the supernode just before the current group
  // joins it if its parent is in the group and the merged block is small or nearly full. The
  // rows below a merged group are those below its top supernode.
  std::vector<bool> joins_next(num_fs, false);
  {
    int top = num_fs - 1;
    double cols = 0, nonzeros = 0, below = 0;
    for (int s = num_fs - 1; s >= 0; --s) {
      const double ncols = fs_first[s + 1] - fs_first[s];
      if (s == num_fs - 1 || !joins_next[s]) {
        top = s;
        cols = ncols;
        nonzeros = fs_nonzeros[s];
        below = count2[fs_first[s]] - ncols;
      }
      if (s == 0) break;
      const int c = s - 1;
      if (fs_parent[c] < s || fs_parent[c] > top) continue;
      const double merged_cols = cols + (fs_first[s] - fs_first[c]);
      const double entries = merged_cols * (merged_cols + 1) / 2 + merged_cols * below;
      const double merged_nonzeros = nonzeros + fs_nonzeros[c];
      const double zeros = 1.0 - merged_nonzeros / entries;
      if (merged_cols <= options_.relax_small ||
          (merged_cols <= options_.relax_medium && zeros <= options_.relax_medium_zeros) ||
          zeros <= options_.relax_zeros) {
        joins_next[c] = true;
        cols = merged_cols;
        nonzeros = merged_nonzeros;
      }
    }
  }
  first_.clear();
  for (int s = 0; s < num_fs; ++s)
    if (s == 0 || !joins_next[s - 1]) first_.push_back(fs_first[s]);
  const int num_sn = static_cast<int>(first_.size());
  first_.push_back(static_cast<int>(n));

  // Front rows of every supernode: its columns, then (ascending) the rows below them of its
  // columns of A and of its children's fronts. Its parent is the supernode of its first row
  // below (where its update matrix goes).
  std::vector<int> sn_of(n);
  for (int s = 0; s < num_sn; ++s)
    for (int j = first_[s]; j < first_[s + 1]; ++j) sn_of[j] = s;
  std::vector<std::vector<int>> kids(num_sn);
  row_start_.assign(1, 0);
  rows_.clear();
  parent_.assign(num_sn, -1);
  value_start_.assign(1, 0);
  std::fill(flag.begin(), flag.end(), -1);
  flops_ = 0.0;
  for (int s = 0; s < num_sn; ++s) {
    const int f = first_[s], l = first_[s + 1] - 1;
    for (int j = f; j <= l; ++j) rows_.push_back(j);
    const size_t below_begin = rows_.size();
    auto add = [&](int r) {
      if (r > l && flag[r] != s) {
        flag[r] = s;
        rows_.push_back(r);
      }
    };
    for (int j = f; j <= l; ++j)
      for (int e = lower_start_[j]; e < lower_start_[j + 1]; ++e) add(lower_row_[e]);
    for (int c : kids[s])
      for (int e = row_start_[c] + (first_[c + 1] - first_[c]); e < row_start_[c + 1]; ++e)
        add(rows_[e]);
    std::sort(rows_.begin() + below_begin, rows_.end());
    row_start_.push_back(static_cast<int>(rows_.size()));
    if (rows_.size() > below_begin) {
      parent_[s] = sn_of[rows_[below_begin]];
      kids[parent_[s]].push_back(s);
    }
    const double m = rows_.size() - (row_start_[s]), ns = l - f + 1, r = m - ns;
    value_start_.push_back(value_start_.back() + static_cast<long>(m * ns));
    flops_ += ns * ns * ns / 3 + r * ns * ns + r * r * ns;
  }
  factor_entries_ = value_start_.back();
  // Children lists in order, and the work areas of Factorize: the largest front and the
  // largest stack of update matrices (simulated in the same postorder).
  kids_start_.assign(1, 0);
  kids_.clear();
  for (int s = 0; s < num_sn; ++s) {
    kids_.insert(kids_.end(), kids[s].begin(), kids[s].end());
    kids_start_.push_back(static_cast<int>(kids_.size()));
  }
  max_front_ = max_stack_ = 1;
  long depth = 0;
  std::vector<int> pending;  // supernodes whose update matrix is on the stack
  for (int s = 0; s < num_sn; ++s) {
    const long m = row_start_[s + 1] - row_start_[s], r = m - (first_[s + 1] - first_[s]);
    max_front_ = std::max(max_front_, m * m);
    for (auto c = kids[s].rbegin(); c != kids[s].rend(); ++c) {
      // Postorder puts the children on top; anything else would be a bug of the analysis.
      if (pending.empty() || pending.back() != *c) {
        message_ = "internal error: supernodes not in postorder";
        return false;
      }
      pending.pop_back();
      const long cr = row_start_[*c + 1] - row_start_[*c] - (first_[*c + 1] - first_[*c]);
      depth -= cr * cr;
    }
    if (r > 0) pending.push_back(s);
    depth += r * r;
    max_stack_ = std::max(max_stack_, depth);
  }
  return true;
}

bool SupernodalCholesky::Factorize(const SparseMatrix& input) {
  message_.clear();
  SparseMatrix compressed;
  const SparseMatrix& A = input.isCompressed() ? input : (compressed = input, compressed);
  long lower = 0;
  for (int c = 0; c < A.outerSize(); ++c)
    for (long p = A.outerIndexPtr()[c]; p < A.outerIndexPtr()[c + 1]; ++p)
      lower += A.innerIndexPtr()[p] >= c;
  if (A.rows() != n_ || A.cols() != n_ || lower != nnz_lower_) {
    message_ = "Factorize: expected the pattern given to Analyze (" + std::to_string(n_) +
               " unknowns, " + std::to_string(nnz_lower_) + " lower entries)";
    return false;
  }
  const double* a = A.valuePtr();
  const int num_sn = static_cast<int>(first_.size()) - 1;
  std::vector<int> local(n_);
  // The fronts are processed in postorder, so the update matrices (Schur complements passed to
  // the parent, r × r column-major) form a stack: a supernode's children are on top of it.
  // Both work areas are sized by Analyze, so that no large block is allocated per supernode.
  DoubleBuffer front, stack;
  front.Allocate(max_front_);
  stack.Allocate(max_stack_);
  long top = 0;  // stack size in doubles
  if (values_.size() != factor_entries_) values_.Allocate(factor_entries_);
  for (int s = 0; s < num_sn; ++s) {
    const int f = first_[s], ns = first_[s + 1] - f;
    const int* rows = rows_.data() + row_start_[s];
    const int m = row_start_[s + 1] - row_start_[s], r = m - ns;
    for (int i = 0; i < m; ++i) local[rows[i]] = i;
    Eigen::Map<Eigen::MatrixXd> F(front.data(), m, m);
    F.triangularView<Eigen::Lower>().setZero();
    for (int j = 0; j < ns; ++j)
      for (int e = lower_start_[f + j]; e < lower_start_[f + j + 1]; ++e)
        F(local[lower_row_[e]], j) += a[lower_src_[e]];
    // Extend-add of the children (the last child is on top): their rows below are rows of this
    // front, in the same ascending order.
    for (auto c = kids_start_[s + 1]; c-- > kids_start_[s];) {
      const int child = kids_[c];
      const int cn = first_[child + 1] - first_[child];
      const int* crows = rows_.data() + row_start_[child] + cn;
      const long cr = row_start_[child + 1] - row_start_[child] - cn;
      top -= cr * cr;
      const double* U = stack.data() + top;
      for (long q = 0; q < cr; ++q) {
        const int lq = local[crows[q]];
        for (long p = q; p < cr; ++p) F(local[crows[p]], lq) += U[p + q * cr];
      }
    }
    Eigen::Ref<Eigen::MatrixXd> F11 = F.topLeftCorner(ns, ns);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(F11);  // in place: F11 := L11
    if (llt.info() != Eigen::Success) {
      message_ = "the matrix is not positive definite (non-positive pivot among elimination steps " +
                 std::to_string(f) + " ... " + std::to_string(f + ns - 1) + ")";
      return false;
    }
    if (r > 0) {
      auto L21 = F.bottomLeftCorner(r, ns);
      F11.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(L21);
      auto F22 = F.bottomRightCorner(r, r);
      F22.selfadjointView<Eigen::Lower>().rankUpdate(L21, -1.0);  // F22 − L21 L21ᵀ
      Eigen::Map<Eigen::MatrixXd>(stack.data() + top, r, r) = F22;
      top += static_cast<long>(r) * r;
    }
    Eigen::Map<Eigen::MatrixXd>(values_.data() + value_start_[s], m, ns) = F.leftCols(ns);
  }
  return true;
}

void SupernodalCholesky::SolveL(const double* b, double* z) const {
  const int num_sn = static_cast<int>(first_.size()) - 1;
  Eigen::VectorXd y(n_), w;
  for (long k = 0; k < n_; ++k) y(k) = b[perm_[k]];
  for (int s = 0; s < num_sn; ++s) {
    const int f = first_[s], ns = first_[s + 1] - f;
    const int* rows = rows_.data() + row_start_[s];
    const int m = row_start_[s + 1] - row_start_[s], r = m - ns;
    const Eigen::Map<const Eigen::MatrixXd> L(values_.data() + value_start_[s], m, ns);
    auto ys = y.segment(f, ns);
    L.topRows(ns).triangularView<Eigen::Lower>().solveInPlace(ys);
    if (r == 0) continue;
    w.noalias() = L.bottomRows(r) * ys;
    for (int i = 0; i < r; ++i) y(rows[ns + i]) -= w(i);
  }
  std::copy(y.data(), y.data() + n_, z);
}

void SupernodalCholesky::SolveLt(const double* z, double* x) const {
  const int num_sn = static_cast<int>(first_.size()) - 1;
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(z, n_), w;
  for (int s = num_sn - 1; s >= 0; --s) {
    const int f = first_[s], ns = first_[s + 1] - f;
    const int* rows = rows_.data() + row_start_[s];
    const int m = row_start_[s + 1] - row_start_[s], r = m - ns;
    const Eigen::Map<const Eigen::MatrixXd> L(values_.data() + value_start_[s], m, ns);
    auto ys = y.segment(f, ns);
    if (r > 0) {
      w.resize(r);
      for (int i = 0; i < r; ++i) w(i) = y(rows[ns + i]);
      ys.noalias() -= L.bottomRows(r).transpose() * w;
    }
    L.topRows(ns).triangularView<Eigen::Lower>().transpose().solveInPlace(ys);
  }
  for (long k = 0; k < n_; ++k) x[perm_[k]] = y(k);
}

void SupernodalCholesky::Solve(const double* b, double* x) const {
  Eigen::VectorXd z(n_);
  SolveL(b, z.data());
  SolveLt(z.data(), x);
}

Eigen::VectorXd SupernodalCholesky::Solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x(b.size());
  Solve(b.data(), x.data());
  return x;
}

}  // namespace ew::sparse
