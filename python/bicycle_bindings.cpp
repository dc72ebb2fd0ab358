// whipple.Bicycle: a validated parameter set (whipple/core/parameter_set.hpp), from a built-in
// name, a parameter file or a dict, with the paper's symbols as read-only attributes; hashable,
// picklable, and shown in Jupyter as its parameters and critical speeds.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "html.hpp"
#include "python_error.hpp"
#include "python_json.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/parameters_text.hpp"
#include "whipple/core/validate_parameters.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::python {
namespace {

/// The bicycle `read(options)` gives from `source`, as the command's --accept-measured-inertia
/// does: a refusal the waiver lifts names the argument, and each body whose principal moments
/// break the triangle inequality (only with the waiver) gets one UserWarning.
/// @throws ParameterError as `read`; py::error_already_set if the warnings filter turns the
///   warning into an error
template <class Read>
ParameterSet measured(Read&& read, const std::string& source, bool accept_measured_inertia) {
  constexpr std::string_view kArgument = "accept_measured_inertia=True";
  const ParameterSet bicycle = [&] {
    try {
      return read(ValidationOptions{.accept_measured_inertia = accept_measured_inertia});
    } catch (const ParameterError& error) {
      throw with_measured_inertia_hint(error, kArgument);
    }
  }();
  warn_each(waived_inertia_warnings(bicycle, source, kArgument));
  return bicycle;
}

/// The built-in or data bicycle `name` or the parameter file it names, as for --bicycle.
ParameterSet bicycle_by_name(const py::object& name, bool accept_measured_inertia) {
  const std::string spec = path_argument(name, "name");
  return measured([&](const ValidationOptions& options) { return load_bicycle(spec, options); }, spec,
                  accept_measured_inertia);
}

/// The file at `path`: JSON if it ends in ".json", else the text format.
ParameterSet bicycle_from_file(const py::object& path, bool accept_measured_inertia) {
  const std::filesystem::path file(path_argument(path, "path"));
  return measured(
      [&](const ValidationOptions& options) {
        return file.extension() == ".json" ? read_parameters_json_file(file, options)
                                           : read_parameters_text_file(file, options);
      },
      file.string(), accept_measured_inertia);
}

/// An int or a float (not a bool), or a numpy scalar of an integer or floating type.
bool is_number(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return false;
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) return true;
  if (!py::hasattr(value, "dtype") || py::isinstance<py::array>(value)) return false;
  const std::string kind = py::str(value.attr("dtype").attr("kind")).cast<std::string>();
  return kind == "i" || kind == "u" || kind == "f";
}

/// A number that JSON cannot hold is refused as the readers refuse it in a text file.
/// @throws ParameterError (not_finite) naming the parameter.
void check_finite(py::handle number, const std::string& name) {
  const double x = number.cast<double>();
  if (!std::isfinite(x)) throw ParameterError("dict", name, ParameterRule::not_finite, format_exact(x));
}

/// Each parameter is a finite number or a dict of them ({"value": x, "uncertainty": sigma}).
/// @throws py::type_error naming the parameter otherwise; ParameterError for one not finite.
void check_parameter_types(const py::dict& parameters) {
  for (const auto& [key, value] : parameters) {
    const std::string name = py::str(key).cast<std::string>();
    bool numbers = is_number(value);
    if (numbers) check_finite(value, name);
    if (py::isinstance<py::dict>(value)) {
      numbers = true;
      for (const auto& [part, number] : value.cast<py::dict>()) {
        numbers = numbers && is_number(number);
        if (numbers) check_finite(number, name);
      }
    }
    if (!numbers)
      throw py::type_error("Bicycle.from_dict: " + name + ": " +
                           py::str(value.get_type().attr("__name__")).cast<std::string>() +
                           " is not a number or {'value': x, 'uncertainty': sigma}");
  }
}

/// `values` in the form of a JSON parameter file's "parameters" (or the whole file, with
/// "parameters"), read by the JSON reader: the same rules and messages, "dict" as the source.
ParameterSet bicycle_from_dict(const py::dict& values, const std::optional<std::string>& name,
                               bool accept_measured_inertia) {
  const bool file_form = values.contains("parameters");
  if (file_form && !py::isinstance<py::dict>(values["parameters"]))
    throw py::type_error("Bicycle.from_dict: parameters: not a dict");
  check_parameter_types(file_form ? values["parameters"].cast<py::dict>() : values);
  output::Json document = to_json(values, "Bicycle.from_dict");
  if (!file_form) document = {{"parameters", std::move(document)}};
  if (name) document["name"] = *name;
  const std::string text = output::to_json_text(document);
  return measured(
      [&](const ValidationOptions& options) {
        std::istringstream in(text);
        return read_parameters_json(in, "dict", "dict", options);
      },
      "dict", accept_measured_inertia);
}

py::dict values_dict(const ParameterSet& set) {
  py::dict dict;
  for (const ParameterField& field : kParameterFields)
    dict[py::str(std::string(field.name))] = set.values.*field.member;
  return dict;
}

py::dict uncertainties_dict(const ParameterSet& set) {
  py::dict dict;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const std::optional<double>& sigma = set.uncertainties[i];
    dict[py::str(std::string(kParameterFields[i].name))] =
        sigma ? py::object(py::float_(*sigma)) : py::object(py::none());
  }
  return dict;
}

/// The bicycle's state for pickle: (name, the 26 values, the 26 uncertainties or None), in the
/// order of kParameterFields: everything operator== compares.
py::tuple bicycle_state(const ParameterSet& set) {
  py::tuple values(kParameterCount);
  py::tuple sigmas(kParameterCount);
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    values[i] = py::float_(set.values.*kParameterFields[i].member);
    const std::optional<double>& sigma = set.uncertainties[i];
    sigmas[i] = sigma ? py::object(py::float_(*sigma)) : py::object(py::none());
  }
  return py::make_tuple(py::str(set.name), values, sigmas);
}

/// The bicycle of a state bicycle_state gave, validated again (a waived inertia stays waived:
/// the pickled bicycle passed the rules once, maybe with accept_measured_inertia).
/// @throws py::type_error for a state of another form; ParameterError for values that break a rule.
ParameterSet bicycle_of_state(const py::tuple& state) {
  const auto sized = [](py::handle part) {
    return py::isinstance<py::tuple>(part) && py::len(part) == kParameterCount;
  };
  if (state.size() != 3 || !py::isinstance<py::str>(state[0]) || !sized(state[1]) || !sized(state[2]))
    throw py::type_error("Bicycle.__setstate__: expected (name, 26 values, 26 uncertainties or None)");
  ParameterSet set;
  set.name = state[0].cast<std::string>();
  const py::tuple values = state[1];
  const py::tuple sigmas = state[2];
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    set.values.*kParameterFields[i].member = values[i].cast<double>();
    if (!sigmas[i].is_none()) set.uncertainties[i] = sigmas[i].cast<double>();
  }
  validate(set, "pickle", ValidationOptions{.accept_measured_inertia = true});
  return set;
}

/// `x` for a table cell: the shortest text that reads back as the same double.
std::string cell(const std::optional<double>& x) { return x ? format_short(*x) : "none"; }

/// The bicycle for Jupyter: a table of its parameters (with their uncertainties where it has
/// any) and one of its critical speeds (whipple/linear/critical_speeds.hpp).
std::string bicycle_html(const ParameterSet& set) {
  const bool sigmas = std::any_of(set.uncertainties.begin(), set.uncertainties.end(),
                                  [](const std::optional<double>& sigma) { return sigma.has_value(); });
  std::vector<std::string> head = {"parameter", "value"};
  if (sigmas) head.emplace_back("uncertainty");
  head.insert(head.end(), {"unit", "meaning"});
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const ParameterField& field = kParameterFields[i];
    rows.push_back({std::string(field.name), cell(set.values.*field.member)});
    if (sigmas) rows.back().push_back(cell(set.uncertainties[i]));
    rows.back().insert(rows.back().end(), {std::string(field.unit), std::string(field.meaning)});
  }
  const CriticalSpeeds speeds = critical_speeds(linear_model(set.values), set.values.g);
  const auto range = speeds.self_stable_range();
  const std::vector<std::vector<std::string>> speed_rows = {
      {"v_d", cell(speeds.v_d), "m/s", "weave: two real roots merge"},
      {"v_w", cell(speeds.v_w), "m/s", "weave turns stable"},
      {"v_c", cell(speeds.v_c), "m/s", "capsize turns unstable"},
      {"self-stable from", cell(range ? std::optional(range->first) : std::nullopt), "m/s", "v_w"},
      {"self-stable to", cell(range ? std::optional(range->second) : std::nullopt), "m/s", "v_c"}};
  return concat({"<div class=\"whipple-bicycle\">",
                 html_table(concat({"Bicycle ", set.name, ": critical speeds"}), {"speed", "value", "unit", "meaning"},
                            speed_rows),
                 html_table(concat({"Bicycle ", set.name, ": parameters"}), head, rows), "</div>"});
}

}  // namespace

void bind_bicycle(py::module_& m) {
  py::class_<ParameterSet> bicycle(m, "Bicycle", R"doc(
A bicycle: the 25 parameters of Table 1 of the paper and g, validated (SI units).

Bicycle("benchmark") is Table 1, Bicycle("simplified") the simplified benchmark of the
supplementary material, Bicycle("Fisher") (or "FisherBenchmark") the measured bicycle of
whipple's data data/bicycles/FisherBenchmark.txt (names case-sensitive, as the files'); an
argument ending in .json or .txt is the path of a parameter file; all as for the whipple
command's --bicycle. Attributes are the paper's symbols as in parameter files
(w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, ..., IFyy), read-only; to change one,
Bicycle.from_dict({**b.to_dict(), "w": 1.1}).

Raises ValueError naming the source, the field and the rule for parameters that are not
physically possible or a file that cannot be read. accept_measured_inertia=True (Bicycle(),
from_file, from_dict) loads a measured bicycle whose principal moments of inertia break the
triangle inequality, with a UserWarning for each such body (data/bicycles/README.md: Browser,
Yellow), as the command's --accept-measured-inertia.)doc");
  bicycle.def(py::init(&bicycle_by_name), py::arg("name") = "benchmark", py::kw_only(),
              py::arg("accept_measured_inertia") = false,
              "A built-in bicycle by name ('benchmark', 'simplified'), a measured one of whipple's data by name "
              "('Fisher', 'Browser', ...), or a .json or .txt parameter file; "
              "accept_measured_inertia: load one whose principal moments of inertia break the triangle "
              "inequality, with a UserWarning for each such body.");
  bicycle.def_static("from_file", &bicycle_from_file, py::arg("path"), py::kw_only(),
                     py::arg("accept_measured_inertia") = false,
                     "The bicycle of a parameter file: JSON if its name ends in .json, else the text "
                     "format (name = value or name = value+/-sigma per line), named after its stem; "
                     "accept_measured_inertia as for Bicycle().");
  bicycle.def_static("from_dict", &bicycle_from_dict, py::arg("values"), py::arg("name") = py::none(), py::kw_only(),
                     py::arg("accept_measured_inertia") = false,
                     "The bicycle of a dict of all 26 parameters by their names (w, c, lam, g, ...): each a "
                     "number or {'value': x, 'uncertainty': sigma}; or a dict in the form of a JSON parameter "
                     "file ({'name': ..., 'parameters': {...}}). Named `name`, else the dict's 'name', else "
                     "'dict'; accept_measured_inertia as for Bicycle().");
  bicycle.def_readonly("name", &ParameterSet::name, "the bicycle's name (built-in name, file stem or given)");
  for (const ParameterField& field : kParameterFields) {
    const std::string doc = std::string(field.meaning) + " [" + std::string(field.unit) + "]";
    bicycle.def_property_readonly(
        std::string(field.name).c_str(),
        [member = field.member](const ParameterSet& set) { return set.values.*member; }, doc.c_str());
  }
  bicycle.def_property_readonly(
      "uncertainties", &uncertainties_dict,
      "the standard uncertainty of each parameter (same units), None where the source gives none");
  bicycle.def("to_dict", &values_dict,
              "the 26 parameter values by name, without their uncertainties (from_dict of it gives the same values)");
  bicycle.def(
      "__eq__", [](const ParameterSet& a, const ParameterSet& b) { return a == b; }, py::is_operator());
  bicycle.def(
      "__hash__", [](const ParameterSet& set) { return py::hash(bicycle_state(set)); },
      "the hash of the name, values and uncertainties: equal bicycles hash equal");
  bicycle.def(py::pickle(&bicycle_state, &bicycle_of_state));
  bicycle.def("_repr_html_", &bicycle_html,
              "the critical speeds and the parameters (with their uncertainties) as HTML tables: how Jupyter "
              "shows a Bicycle (docs/python.md)");
  bicycle.def("__repr__", [](const ParameterSet& set) {
    return "<whipple.Bicycle " + py::repr(py::str(set.name)).cast<std::string>() + ">";
  });
}

}  // namespace whipple::python
