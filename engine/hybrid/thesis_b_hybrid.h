// The numerical examples of thesis B §7.4 (SI units).
#pragma once

#include <Eigen/Dense>

#include "hybrid/hybrid_spec.h"

namespace ew::hybrid {

/// §7.4.1, Tables 7.1 and 7.3: the chain m1 … m5 (1.34, 2.61, 8.21, 5.12, 1.73 kg) with springs
/// k12 … k45 (82.1, 73.5, 68.2, 73.6 kN/m) and a ground spring of 98.9 kN/m on every mass; the
/// parameters x = (Δm1 … Δm5 ∈ [0, 2] kg, Δkg1 … Δkg5 ∈ [0, 483] kN/m); unit forces on dofs 1
/// and 2 (m1, m2); targets 39 Hz (0.05, 0, 0.2, −0.55, 1) and 55 Hz (1, 0.8, −0.1, 0.01, 0).
HybridSpec FiveDof();

/// Table 7.4 in SI: the modifications x (kg, N/m: the table's kN/m × 1e3) of the columns
/// "DSM [23]", "Algorithm 1, initial guess 1", "initial guess 2", "Algorithm 2".
Eigen::VectorXd FiveDofTable74Dsm();
Eigen::VectorXd FiveDofTable74Alg1Guess1();
Eigen::VectorXd FiveDofTable74Alg1Guess2();
Eigen::VectorXd FiveDofTable74Alg2();

/// §7.4.2, Tables 7.6–7.7: the chain extended to 30 masses (ground springs 98.9 kN/m on all),
/// x = (Δm1 … Δm30 ∈ [0, 2] kg, Δkg1 … Δkg30 ∈ [0, 4.83e5] N/m: the text's "kN/m" is N/m, the
/// bound of §7.4.1), one target at 39 Hz (Table 7.7), the first `nb` masses actuated.
HybridSpec ThirtyDof(int nb);

}  // namespace ew::hybrid
