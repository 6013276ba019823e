// The assignment problems of thesis B chapters 2 and 3, built in code (tests, benchmarks; the
// example projects in assets/examples/ describe the same problems in JSON), and the designs the
// thesis prints, to rebuild its tables. Dof numbers from 0 (the thesis counts from 1).
#pragma once

#include <Eigen/Dense>

#include "assign/assignment_spec.h"

namespace ew::assign {

/// §2.4.1, Tables 2.2–2.3: the Table 2.2 chain (ground spring on every mass); x = Δm1..Δm5 ∈
/// [0, 1.08] kg, Δkg1..Δkg5 ∈ [0, 144.9] kN/m; 50 and 60 Hz with entries 1, 3, 5 prescribed and
/// 2, 4 unknown in Table 2.3's intervals (complete values: the vectors of [9], Table 3.3).
AssignmentSpec FiveDofPartial();
/// Table 2.2 "Proposed method" column (SI) and "Full assignment [9]".
Eigen::VectorXd FiveDofPrintedDesign();
Eigen::VectorXd FiveDofPrintedFullAssignment();

/// §2.4.2, Table 2.4: the 39-dof feeder (FINDINGS.md: tray EJ = 4.5e3, ρA = 12.7 on dofs 0–17,
/// lower beam EJ = 4.5e4, ρA = 16 on 18–35, actuator masses 36–38); x = Δm1..3, Δk1..9; 40 Hz
/// with the upper-beam deflections prescribed to 1 and the rest unknown (cosine: 18 upper-beam
/// entries against (1, 0, 1, 0, …), rotations in rad).
AssignmentSpec Feeder();
Eigen::VectorXd FeederPrintedDesign();

/// §3.4.1, Tables 3.1–3.3: 4 auxiliary masses and 8 springs on the Table 3.1 system, total
/// added mass ≤ 20 kg; with `regularized` the penalty on m7, k17, k67 (γ = 1e9).
AssignmentSpec AuxiliaryExample1(bool regularized);
Eigen::VectorXd AuxiliaryExample1PrintedDesign(bool regularized);

/// §3.4.2, Tables 3.4–3.6: 5 auxiliary masses, each on one spring to a primary mass; 39 and 55
/// Hz (u_{1,2} = −0.55: FINDINGS.md, Table 7.3).
AssignmentSpec AuxiliaryExample2();
/// "Proposed method" and "Reference [44]" columns of Table 3.5.
Eigen::VectorXd AuxiliaryExample2PrintedDesign();
Eigen::VectorXd AuxiliaryExample2Reference44();

}  // namespace ew::assign
