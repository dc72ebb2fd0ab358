// The scalars the nonlinear model is written for: double and forward-mode ceres::Jet (their
// value part: whipple/common/scalar_value.hpp), and the list of scalars the library compiles
// the model for.
#pragma once

#include <ceres/jet.h>

#include "whipple/common/scalar_value.hpp"

/// The forward-mode Jet with N derivatives.
#define WHIPPLE_JET(N) ceres::Jet<double, N>

/// X(prefix, T) for each Jet T the library compiles the model for: 6 and 12 derivatives, the
/// lateral and the full linearization (linearization.hpp); tests that need fewer derivatives
/// seed some of these. The model's templates are defined in the library's sources and
/// instantiated there for these scalars (prefix empty); the headers declare the same
/// instantiations extern (prefix `extern`), so that no other translation unit compiles the
/// model again (the explicit instantiation of [temp.explicit]). Each Jet size costs every
/// templated source of the model a compilation of its own.
#define WHIPPLE_FOR_EACH_JET(X, prefix) X(prefix, WHIPPLE_JET(6)) X(prefix, WHIPPLE_JET(12))

/// X(prefix, T) for double and each Jet of WHIPPLE_FOR_EACH_JET.
#define WHIPPLE_FOR_EACH_SCALAR(X, prefix) X(prefix, double) WHIPPLE_FOR_EACH_JET(X, prefix)
