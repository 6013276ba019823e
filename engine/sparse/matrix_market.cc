#include "sparse/matrix_market.h"

#include <cstdio>
#include <memory>

namespace ew::sparse {

std::string WriteMatrixMarket(const std::string& path, const Eigen::SparseMatrix<double>& A,
                              bool symmetric) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), std::fclose);
  if (!f) return "cannot open " + path + " for writing";
  long entries = 0;
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it)
      entries += !symmetric || it.row() >= it.col();
  bool ok = std::fprintf(f.get(), "%%%%MatrixMarket matrix coordinate real %s\n%ld %ld %ld\n",
                         symmetric ? "symmetric" : "general", static_cast<long>(A.rows()),
                         static_cast<long>(A.cols()), entries) > 0;
  for (int c = 0; ok && c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); ok && it; ++it)
      if (!symmetric || it.row() >= it.col())
        ok = std::fprintf(f.get(), "%ld %ld %.17g\n", static_cast<long>(it.row()) + 1,
                          static_cast<long>(it.col()) + 1, it.value()) > 0;
  if (std::fclose(f.release()) != 0) ok = false;
  return ok ? std::string() : "error writing " + path;
}

}  // namespace ew::sparse
