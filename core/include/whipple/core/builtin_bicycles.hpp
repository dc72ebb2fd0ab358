// The bicycles built in by name: the benchmark of Table 1 and the simplified benchmark of
// supplementary section 5.
#pragma once

#include "whipple/core/parameter_set.hpp"

namespace whipple {

/// The benchmark bicycle, Table 1 (values exact; lambda = pi/10, g = 9.81). Its
/// uncertainties are 0: the caption of Table 1 says "the values given are exact".
ParameterSet benchmark_bicycle();

/// The simplified benchmark, supplementary section 5: Table 1 with planar identical wheels
/// (m = 3 kg, r = 0.35 m, (Ixx, Iyy) = (0.14, 0.28) kg m^2), a point-mass rear frame
/// (I_B = 0) and a massless front frame (m_H = 0, I_H = 0). Uncertainties 0 (exact).
ParameterSet simplified_benchmark_bicycle();

}  // namespace whipple
