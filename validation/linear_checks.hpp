// The sections of the report that check whipple's linearized model (linear/) against the
// paper: the matrices of (5.3), Table 2 (a)(b)(c), Tables 3 and 4, and the symmetry
// (v, lambda) -> (-v, -lambda) of (6.5).
#pragma once

#include <vector>

#include "whipple/validation/paper_values.hpp"
#include "whipple/validation/report.hpp"

namespace whipple::validation {

/// The paper prints 14 decimals (rounding error 5e-15) and says results "may differ from the
/// fifteenth digit on" through floating-point arithmetic (supplementary section 5); 13
/// digits leave one more digit for the rounding of whipple's own double arithmetic.
inline constexpr double kPrintedDigitsThreshold = 13.0;

/// (6.1)-(6.4) and the simplified benchmark's matrices.
std::vector<Section> matrix_sections(const PaperValues& paper);

/// Table 2 (a), (b), (c), Table 3, Table 4.
std::vector<Section> eigenvalue_sections(const PaperValues& paper);

/// Eigenvalues at -v against minus those at v, both bicycles, v = 1, 2, ..., 10 m/s.
Section symmetry_section();

}  // namespace whipple::validation
