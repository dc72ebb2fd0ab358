// The one table of the 26 fields of BicycleParameters: their names in parameter files,
// where they live in the struct, their unit and meaning. Readers, writers, validation and
// the uncertainty store all iterate this table, so no other file lists the fields.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "whipple/core/parameters.hpp"

namespace whipple {

/// One field of BicycleParameters.
struct ParameterField {
  std::string_view name;              ///< key in parameter files (Table 1 symbol; "lam" is lambda)
  double BicycleParameters::*member;  ///< the struct member holding the value
  std::string_view unit;              ///< SI unit, as printed in messages and files
  std::string_view meaning;           ///< one-line description
};

/// Number of fields: the 25 design parameters of Table 1 plus g.
inline constexpr std::size_t kParameterCount = 26;

/// The fields in the order of Table 1 (the order files are written in).
inline constexpr std::array<ParameterField, kParameterCount> kParameterFields{{
    {"w", &BicycleParameters::w, "m", "wheel base"},
    {"c", &BicycleParameters::c, "m", "trail"},
    {"lam", &BicycleParameters::lambda, "rad", "steer axis tilt (pi/2 - head angle)"},
    {"g", &BicycleParameters::g, "N/kg", "gravity"},
    {"rR", &BicycleParameters::rR, "m", "rear wheel radius"},
    {"mR", &BicycleParameters::mR, "kg", "rear wheel mass"},
    {"IRxx", &BicycleParameters::IRxx, "kg m^2", "rear wheel diametral inertia"},
    {"IRyy", &BicycleParameters::IRyy, "kg m^2", "rear wheel axial inertia"},
    {"xB", &BicycleParameters::xB, "m", "rear frame mass centre x"},
    {"zB", &BicycleParameters::zB, "m", "rear frame mass centre z"},
    {"mB", &BicycleParameters::mB, "kg", "rear frame mass"},
    {"IBxx", &BicycleParameters::IBxx, "kg m^2", "rear frame inertia xx"},
    {"IByy", &BicycleParameters::IByy, "kg m^2", "rear frame inertia yy"},
    {"IBzz", &BicycleParameters::IBzz, "kg m^2", "rear frame inertia zz"},
    {"IBxz", &BicycleParameters::IBxz, "kg m^2", "rear frame inertia xz"},
    {"xH", &BicycleParameters::xH, "m", "front frame mass centre x"},
    {"zH", &BicycleParameters::zH, "m", "front frame mass centre z"},
    {"mH", &BicycleParameters::mH, "kg", "front frame mass"},
    {"IHxx", &BicycleParameters::IHxx, "kg m^2", "front frame inertia xx"},
    {"IHyy", &BicycleParameters::IHyy, "kg m^2", "front frame inertia yy"},
    {"IHzz", &BicycleParameters::IHzz, "kg m^2", "front frame inertia zz"},
    {"IHxz", &BicycleParameters::IHxz, "kg m^2", "front frame inertia xz"},
    {"rF", &BicycleParameters::rF, "m", "front wheel radius"},
    {"mF", &BicycleParameters::mF, "kg", "front wheel mass"},
    {"IFxx", &BicycleParameters::IFxx, "kg m^2", "front wheel diametral inertia"},
    {"IFyy", &BicycleParameters::IFyy, "kg m^2", "front wheel axial inertia"},
}};

/// The members of BasicBicycleParameters<T> in the order of kParameterFields, for any scalar
/// (e.g. to seed one ceres::Jet derivative per field). Checked against kParameterFields below.
template <class T>
inline constexpr std::array<T BasicBicycleParameters<T>::*, kParameterCount> kParameterMembers{{
#define WHIPPLE_MEMBER(name) &BasicBicycleParameters<T>::name
    WHIPPLE_MEMBER(w),    WHIPPLE_MEMBER(c),    WHIPPLE_MEMBER(lambda), WHIPPLE_MEMBER(g),    WHIPPLE_MEMBER(rR),
    WHIPPLE_MEMBER(mR),   WHIPPLE_MEMBER(IRxx), WHIPPLE_MEMBER(IRyy),   WHIPPLE_MEMBER(xB),   WHIPPLE_MEMBER(zB),
    WHIPPLE_MEMBER(mB),   WHIPPLE_MEMBER(IBxx), WHIPPLE_MEMBER(IByy),   WHIPPLE_MEMBER(IBzz), WHIPPLE_MEMBER(IBxz),
    WHIPPLE_MEMBER(xH),   WHIPPLE_MEMBER(zH),   WHIPPLE_MEMBER(mH),     WHIPPLE_MEMBER(IHxx), WHIPPLE_MEMBER(IHyy),
    WHIPPLE_MEMBER(IHzz), WHIPPLE_MEMBER(IHxz), WHIPPLE_MEMBER(rF),     WHIPPLE_MEMBER(mF),   WHIPPLE_MEMBER(IFxx),
    WHIPPLE_MEMBER(IFyy),
#undef WHIPPLE_MEMBER
}};

/// Position of `member` in kParameterFields (every member is there: see the checks below).
constexpr std::size_t field_index(double BicycleParameters::*member) {
  std::size_t i = 0;
  while (i + 1 < kParameterCount && kParameterFields[i].member != member) ++i;
  return i;
}

/// The table entry of `member`.
constexpr const ParameterField& field_of(double BicycleParameters::*member) {
  return kParameterFields[field_index(member)];
}

/// The field whose file name is `name`, or nullptr.
constexpr const ParameterField* find_field(std::string_view name) {
  for (const ParameterField& field : kParameterFields)
    if (field.name == name) return &field;
  return nullptr;
}

namespace detail {
constexpr bool fields_distinct() {
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    if (field_index(kParameterFields[i].member) != i) return false;
    if (kParameterMembers<double>[i] != kParameterFields[i].member) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (kParameterFields[i].name == kParameterFields[j].name) return false;
  }
  return true;
}
}  // namespace detail

// Every member of BicycleParameters appears exactly once: the struct holds 26 doubles and
// the table's members and names are distinct, and kParameterMembers lists them in its order.
static_assert(sizeof(BicycleParameters) == kParameterCount * sizeof(double));
static_assert(detail::fields_distinct());

}  // namespace whipple
