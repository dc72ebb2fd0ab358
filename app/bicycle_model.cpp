#include "bicycle_model.hpp"

#include "whipple/common/concat.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple::app {

WhippleModel nonlinear_model(const ParameterSet& bicycle) {
  try {
    return WhippleModel(bicycle.values);
  } catch (const NonlinearModelError& error) {
    throw NonlinearModelError(concat({bicycle.name, ": ", error.what()}));
  }
}

}  // namespace whipple::app
