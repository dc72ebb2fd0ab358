#include "whipple/linear/appendix_a.hpp"

namespace whipple {

template AppendixA appendix_a(const BicycleParameters& p);

}  // namespace whipple
