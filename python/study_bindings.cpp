// Studies from Python: run_study runs a description into its folder's database with the GIL
// released (whipple/study/study_runner.hpp), read_study reads a database into numpy arrays
// (the columns of `whipple study export`, run_columns.hpp) and lists.
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/numpy.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "python_error.hpp"
#include "python_json.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/study/run_columns.hpp"
#include "whipple/study/study_database.hpp"
#include "whipple/study/study_runner.hpp"

namespace whipple::python {
namespace {

using namespace whipple::study;

py::object optional_float(const std::optional<double>& x) {
  return x ? py::object(py::float_(*x)) : py::object(py::none());
}

/// Each column as a numpy array (integers int64, numbers float64 with NaN where absent) or a
/// list of str.
py::dict runs_dict(const std::vector<RunRecord>& runs) {
  py::dict dict;
  const auto n = static_cast<py::ssize_t>(runs.size());
  for (const RunColumn& column : run_columns()) {
    const RunCell probe = runs.empty() ? column.value(RunRecord{}) : column.value(runs.front());
    if (std::holds_alternative<std::string>(probe)) {
      py::list texts;
      for (const RunRecord& r : runs) texts.append(std::get<std::string>(column.value(r)));
      dict[py::str(column.name)] = texts;
    } else if (std::holds_alternative<long>(probe)) {
      py::array_t<long long> values(n);
      long long* out = values.mutable_data();
      for (const RunRecord& r : runs) *out++ = std::get<long>(column.value(r));
      dict[py::str(column.name)] = values;
    } else {
      py::array_t<double> values(n);
      double* out = values.mutable_data();
      for (const RunRecord& r : runs) *out++ = std::get<std::optional<double>>(column.value(r)).value_or(std::nan(""));
      dict[py::str(column.name)] = values;
    }
  }
  return dict;
}

py::dict units_dict() {
  py::dict dict;
  for (const RunColumn& column : run_columns()) dict[py::str(column.name)] = column.unit;
  return dict;
}

py::list boundaries_list(const std::vector<BoundaryRecord>& boundaries) {
  py::list list;
  for (const BoundaryRecord& b : boundaries) {
    py::dict row;
    row["task"] = b.task;
    row["hash"] = b.hash;
    row["bicycle"] = b.bicycle;
    row["speed"] = b.speed;
    row["push"] = to_string(b.push);
    row["recovers"] = optional_float(b.recovers);
    row["does_not_recover"] = optional_float(b.does_not_recover);
    row["outcome_above"] = b.outcome_above ? py::object(py::str(to_string(*b.outcome_above))) : py::object(py::none());
    py::list edges;
    for (const BoundaryEdge& e : b.edges) {
      py::dict edge;
      edge["low"] = e.low;
      edge["high"] = e.high;
      edge["at_low"] = to_string(e.at_low);
      edge["at_high"] = to_string(e.at_high);
      edges.append(edge);
    }
    row["edges"] = edges;
    row["converged"] = b.converged;
    row["linear_push"] = optional_float(b.linear_push);
    row["runs"] = b.runs;
    row["cpu_seconds"] = b.cpu_seconds;
    list.append(row);
  }
  return list;
}

py::dict identity_dict(const StudyIdentity& identity) {
  py::dict dict;
  dict["description"] = to_python(output::Json::parse(identity.description));
  dict["description_hash"] = identity.description_hash;
  dict["version"] = identity.version;
  dict["commit"] = identity.commit;
  dict["created"] = identity.created;
  dict["run_count"] = identity.run_count;
  dict["boundary_count"] = identity.boundary_count;
  py::list bicycles;
  for (const BicycleSpeeds& b : identity.bicycles) {
    py::dict speeds;
    speeds["bicycle"] = b.bicycle;
    speeds["v_d"] = optional_float(b.v_d);
    speeds["v_w"] = optional_float(b.v_w);
    speeds["v_c"] = optional_float(b.v_c);
    bicycles.append(speeds);
  }
  dict["bicycles"] = bicycles;
  return dict;
}

py::dict read_study(const py::object& folder) {
  StudyDatabase database = StudyDatabase::open(path_argument(folder, "folder"));
  std::vector<RunRecord> runs;
  std::vector<BoundaryRecord> boundaries;
  {
    py::gil_scoped_release release;
    runs = database.runs();
    boundaries = database.boundaries();
  }
  py::dict study;
  study["identity"] = identity_dict(database.identity());
  study["runs"] = runs_dict(runs);
  study["units"] = units_dict();
  study["boundaries"] = boundaries_list(boundaries);
  return study;
}

py::dict run_study_folder(const py::object& description, const py::object& output_folder, int jobs, bool resume) {
  const std::string output = path_argument(output_folder, "output");
  const StudyDescription parsed =
      py::isinstance<py::dict>(description)
          ? parse_study_description(output::to_json_text(to_json(description, "description")), "description",
                                    std::filesystem::current_path())
          : read_study_description(
                path_argument(description, "description (a dict or the path of a description file)"));
  if (jobs < 0) throw py::value_error("jobs: " + std::to_string(jobs) + " must be 0 (one per core) or more");
  // As the command warns: one UserWarning for each body the description's waiver let through.
  warn_each(waived_inertia_warnings(parsed, "\"accept_measured_inertia\""));
  StudyRunOptions options;
  options.jobs = jobs;
  options.resume = resume;
  const auto error = std::make_shared<PythonError>();
  options.interrupt = InterruptPoll{error};
  StudyRunReport report;
  {
    py::gil_scoped_release release;
    report = run_study(parsed, output, options);
  }
  error->raise();
  py::dict outcomes;
  for (std::size_t o = 0; o < report.outcomes.size(); ++o)
    outcomes[to_string(static_cast<Outcome>(o))] = report.outcomes[o];
  py::dict result;
  result["total"] = report.total;
  result["done_before"] = report.done_before;
  result["done_now"] = report.done_now;
  result["outcomes"] = outcomes;
  result["seconds"] = report.seconds;
  result["cpu_seconds"] = report.cpu_seconds;
  return result;
}

}  // namespace

void bind_study(py::module_& m) {
  m.def("read_study", &read_study, py::arg("folder"),
        "The study in `folder` (its study.sqlite): {'identity': the description, version, commit,\n"
        "creation date and the bicycles' linear critical speeds; 'runs': each column of `whipple study\n"
        "export` as a numpy array (int64 or float64, NaN where a value is absent) or a list of str,\n"
        "ordered by run; 'units': the unit of each column ('' for none); 'boundaries': one dict per\n"
        "speed of the boundary search (recovers, does_not_recover, outcome_above, linear_push, None where\n"
        "absent; edges, a list of dicts low, high, at_low, at_high; converged)}.");
  m.def("run_study", &run_study_folder, py::arg("description"), py::arg("output"), py::kw_only(), py::arg("jobs") = 0,
        py::arg("resume") = false,
        "Runs a study, as `whipple study DESCRIPTION --output OUTPUT --no-plot`: `description` a dict in\n"
        "the form of a description file (`whipple study --example`; bicycle paths relative to the\n"
        "current folder) or the path of one; rows committed to OUTPUT/study.sqlite as they finish, on\n"
        "`jobs` worker threads (0: one per core); resume=True continues the study OUTPUT holds. The GIL\n"
        "is released while it runs; Ctrl-C stops it after the next committed row with KeyboardInterrupt\n"
        "once the rows in flight are done (resume=True goes on from the rows committed). Returns {'total', "
        "'done_before', 'done_now', 'outcomes' (runs per\n"
        "outcome), 'seconds', 'cpu_seconds'}; read the rows with read_study(OUTPUT).");
}

}  // namespace whipple::python
