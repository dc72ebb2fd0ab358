#include "whipple/validation/paper_values.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <istream>

#include "whipple/common/concat.hpp"

namespace whipple::validation {
namespace {

using Json = nlohmann::json;

/// One reference file, with the path its errors carry.
struct ReferenceFile {
  std::string name;
  Json json;

  [[noreturn]] void fail(const std::string& field, const std::string& rule) const {
    throw ReferenceDataError(concat({name, ": '", field, "' ", rule}));
  }

  const Json& at(const Json& object, const std::string& field) const {
    if (!object.is_object() || !object.contains(field)) fail(field, "is missing");
    return object.at(field);
  }

  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "must be a number");
    return value.get<double>();
  }

  double number(const std::string& field) const { return number(at(json, field), field); }

  std::string text(const std::string& field) const {
    const Json& value = at(json, field);
    if (!value.is_string()) fail(field, "must be a string");
    return value.get<std::string>();
  }

  Eigen::Matrix2d matrix(const std::string& field) const {
    const Json& value = at(json, field);
    if (!value.is_array() || value.size() != 2 || !value[0].is_array() || value[0].size() != 2 ||
        !value[1].is_array() || value[1].size() != 2) {
      fail(field, "must be a 2x2 array of rows");
    }
    Eigen::Matrix2d m;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) m(i, j) = number(value[i][j], field);
    }
    return m;
  }

  const Json& rows() const {
    const Json& value = at(json, "rows");
    if (!value.is_array() || value.empty()) fail("rows", "must be a non-empty array");
    for (const Json& row : value) {
      if (!row.is_array() || row.size() != 3) fail("rows", "must hold rows of 3 cells");
    }
    return value;
  }
};

ReferenceFile parse_file(std::istream& in, const std::string& source) {
  ReferenceFile file{source, Json::parse(in, nullptr, false)};
  if (file.json.is_discarded()) throw ReferenceDataError(concat({file.name, ": not valid JSON"}));
  return file;
}

ReferenceFile read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ReferenceDataError(concat({"cannot read the reference file ", path.string()}));
  return parse_file(in, path.string());
}

PaperMatrices matrices(const ReferenceFile& file) {
  return {file.text("source"), file.matrix("M"), file.matrix("C1"), file.matrix("K0"), file.matrix("K2")};
}

PaperCharacteristicValues characteristic(const ReferenceFile& file) {
  const Json& lambda_w = file.at(file.json, "lambda_w");
  return {.source = file.text("source"),
          .lambda_s1 = file.number(file.at(file.at(file.json, "lambda_s1"), "plus_minus"), "lambda_s1.plus_minus"),
          .lambda_s2 = file.number(file.at(file.at(file.json, "lambda_s2"), "plus_minus"), "lambda_s2.plus_minus"),
          .v_d = file.number("v_d"),
          .lambda_d = file.number("lambda_d"),
          .v_w = file.number("v_w"),
          .lambda_w_re = file.number(file.at(lambda_w, "re"), "lambda_w.re"),
          .lambda_w_im = file.number(file.at(lambda_w, "im_plus_minus"), "lambda_w.im_plus_minus"),
          .v_c = file.number("v_c"),
          .lambda_c = file.number("lambda_c")};
}

/// A real-root cell: a number, or {"plus_minus": x} for a cell printed "+- x".
double real_root(const ReferenceFile& file, const Json& cell, bool& plus_minus) {
  if (cell.is_object()) {
    plus_minus = true;
    return file.number(file.at(cell, "plus_minus"), "rows[].plus_minus");
  }
  return file.number(cell, "rows[]");
}

/// The weave table (v, Re, Im; null Re and Im where there is no weave) joined row by row
/// with the real-root table (v, capsize, castering) of the same speeds.
PaperEigenvalueTable eigenvalue_table(const ReferenceFile& weave, const ReferenceFile& real) {
  const Json& weave_rows = weave.rows();
  const Json& real_rows = real.rows();
  if (weave_rows.size() != real_rows.size()) real.fail("rows", concat({"must list the speeds of ", weave.name}));
  PaperEigenvalueTable table{weave.text("source"), real.text("source"), {}};
  for (std::size_t k = 0; k < weave_rows.size(); ++k) {
    PaperEigenvalueRow row;
    row.v = weave.number(weave_rows[k][0], "rows[].v");
    if (real.number(real_rows[k][0], "rows[].v") != row.v)
      real.fail("rows", concat({"must list the speeds of ", weave.name}));
    if (!weave_rows[k][1].is_null() || !weave_rows[k][2].is_null()) {
      row.weave.emplace(weave.number(weave_rows[k][1], "rows[].Re"), weave.number(weave_rows[k][2], "rows[].Im"));
    }
    bool capsize_pm = false, castering_pm = false;
    row.capsize = real_root(real, real_rows[k][1], capsize_pm);
    row.castering = real_root(real, real_rows[k][2], castering_pm);
    if (capsize_pm != castering_pm) real.fail("rows", "must print both roots of a row as +- or neither");
    row.plus_minus = capsize_pm;
    table.rows.push_back(row);
  }
  return table;
}

PaperSection8 section8(const ReferenceFile& file) {
  const Json& initial = file.at(file.json, "initial");
  const auto start = [&](const char* field) {
    return file.number(file.at(initial, field), concat({"initial.", field}));
  };
  return {.source = file.text("source"),
          .phi = start("phi"),
          .delta = start("delta"),
          .theta_R = start("theta_R"),
          .phi_dot = start("phi_dot"),
          .delta_dot = start("delta_dot"),
          .v = start("v"),
          .duration = file.number("duration"),
          .speed_up = file.number("speed_up"),
          .period = file.number("period"),
          .linearized_period = file.number("linearized_period")};
}

}  // namespace

PaperMatrices read_paper_matrices(const std::filesystem::path& file) { return matrices(read_file(file)); }

PaperCharacteristicValues read_characteristic_values(const std::filesystem::path& file) {
  return characteristic(read_file(file));
}

PaperEigenvalueTable read_eigenvalue_table(const std::filesystem::path& weave_file,
                                           const std::filesystem::path& real_file) {
  return eigenvalue_table(read_file(weave_file), read_file(real_file));
}

PaperSection8 read_section8(const std::filesystem::path& file) { return section8(read_file(file)); }

PaperMatrices read_paper_matrices(std::istream& in, const std::string& source) {
  return matrices(parse_file(in, source));
}

PaperCharacteristicValues read_characteristic_values(std::istream& in, const std::string& source) {
  return characteristic(parse_file(in, source));
}

PaperEigenvalueTable read_eigenvalue_table(std::istream& weave, const std::string& weave_source, std::istream& real,
                                           const std::string& real_source) {
  return eigenvalue_table(parse_file(weave, weave_source), parse_file(real, real_source));
}

PaperSection8 read_section8(std::istream& in, const std::string& source) { return section8(parse_file(in, source)); }

PaperValues read_paper_values(const std::filesystem::path& directory) {
  return {read_paper_matrices(directory / "benchmark_matrices.json"),
          read_paper_matrices(directory / "simplified_matrices.json"),
          read_characteristic_values(directory / "benchmark_table2a.json"),
          read_eigenvalue_table(directory / "benchmark_table2b.json", directory / "benchmark_table2c.json"),
          read_eigenvalue_table(directory / "simplified_table3.json", directory / "simplified_table4.json"),
          read_section8(directory / "benchmark_section8.json")};
}

}  // namespace whipple::validation
