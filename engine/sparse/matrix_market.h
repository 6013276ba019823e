// Matrix Market coordinate files (https://math.nist.gov/MatrixMarket/formats.html) of sparse
// matrices, for exchanging models with other tools (the SciPy comparison of bench/modal_cross.cc).
#pragma once

#include <Eigen/Sparse>
#include <string>

namespace ew::sparse {

/// Writes A as "%%MatrixMarket matrix coordinate real general", or, with `symmetric`, only its
/// lower triangle as "... real symmetric" (A must then be symmetric; that is not checked).
/// Values with 17 significant digits, so that they read back exactly. Returns an empty string,
/// or what went wrong ("cannot open <path> for writing", "error writing <path>").
std::string WriteMatrixMarket(const std::string& path, const Eigen::SparseMatrix<double>& A,
                              bool symmetric);

}  // namespace ew::sparse
