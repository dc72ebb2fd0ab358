// The names of the eigenmodes of the linearized bicycle (section 6(b) of Meijaard et al.
// 2007) and the rule that attaches them to the four eigenvalues at one speed.
#pragma once

#include <string_view>

namespace whipple {

/// The mode an eigenvalue belongs to.
///
/// Above v_d (the speed where two real roots merge into an oscillatory pair) the four
/// eigenvalues are the weave pair, the capsize root and the castering root (section 6(b)).
/// Below v_d there are no such modes but two inverted-pendulum pairs: at v = 0 the roots
/// are +-lambda_s1 and +-lambda_s2 (Table 2(a), 0 < s1 < s2). Each pair is named after its
/// stable member, as Table 4's v = 0 row does ("+-3.32 capsize, +-5.69 castering"): the
/// pair +-lambda_s1 is `capsize`, the pair +-lambda_s2 is `castering`. The falling (here
/// positive) members are the roots that merge into the weave at v_d.
///
/// Why the falling roots carry no name of their own: the symmetry (v, lambda) ->
/// (-v, -lambda) of (6.5) maps the capsize root just above v = 0 to a falling root just
/// below v = 0, and these two lie on one continuous branch through v = 0 (a branch is
/// continuous in v, and at v = 0 the two sets of roots coincide). A separate name for the
/// falling roots would therefore jump at v = 0 on any labelling that gives mirrored roots
/// mirrored names; pair names do not jump anywhere.
///
/// Bicycles whose capsize and castering roots merge into a second oscillatory pair at low
/// speed (the measured bicycles without rider of data/bicycles) keep those names on that
/// pair: the member with positive imaginary part is `capsize`, its conjugate `castering`,
/// until the pair splits again into the two real roots (larger: capsize).
enum class Mode {
  weave,      ///< the oscillatory pair that forms at v_d and stabilizes at v_w
  capsize,    ///< the real root that crosses 0 at v_c; below v_d its pendulum pair +-s1
  castering,  ///< the large negative real root; below v_d its pendulum pair +-s2
};

/// "weave", "capsize" or "castering".
std::string_view to_string(Mode mode);

}  // namespace whipple
