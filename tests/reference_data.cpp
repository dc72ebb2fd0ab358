#include "reference_data.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"

namespace whipple::test {
namespace {

using nlohmann::json;

const std::filesystem::path kData(whipple::data_directory());

struct ReferenceFile {
  std::string name;
  json content;
};

ReferenceFile read(std::string_view file) {
  ReferenceFile out{std::string(file), {}};
  std::ifstream in(kData / "reference" / out.name);
  if (!in) throw std::runtime_error(out.name + ": cannot be read");
  try {
    out.content = json::parse(in);
    if (!out.content.at("source").is_string()) throw std::runtime_error("\"source\" not text");
  } catch (const std::exception& error) {
    throw std::runtime_error(out.name + ": " + error.what());
  }
  return out;
}

// Any layout error in `body` is reported naming the file.
template <class Body>
auto parse(std::string_view file, Body&& body) {
  const ReferenceFile f = read(file);
  try {
    return body(f.content);
  } catch (const std::exception& error) {
    throw std::runtime_error(f.name + ": " + error.what());
  }
}

Eigen::Matrix2d matrix(const json& rows) {
  if (rows.size() != 2 || rows[0].size() != 2 || rows[1].size() != 2)
    throw std::runtime_error("a matrix is not 2x2");
  Eigen::Matrix2d m;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

RealCell real_cell(const json& cell) {
  if (cell.is_object()) return {cell.at("plus_minus").get<double>(), true};
  return {cell.get<double>(), false};
}

const json& row_of_three(const json& row) {
  if (row.size() != 3) throw std::runtime_error("a table row is not [v, a, b]");
  return row;
}

}  // namespace

ReferenceMatrices reference_matrices(std::string_view file) {
  return parse(file, [](const json& j) {
    return ReferenceMatrices{j["source"], {matrix(j.at("M")), matrix(j.at("C1")),
                                           matrix(j.at("K0")), matrix(j.at("K2"))}};
  });
}

ReferenceTable<WeaveRow> reference_weave_table(std::string_view file) {
  return parse(file, [](const json& j) {
    ReferenceTable<WeaveRow> table{j["source"], {}};
    for (const json& row : j.at("rows")) {
      WeaveRow r{row_of_three(row)[0].get<double>(), std::nullopt};
      if (!row[1].is_null() || !row[2].is_null())
        r.weave = std::complex<double>(row[1].get<double>(), row[2].get<double>());
      table.rows.push_back(r);
    }
    return table;
  });
}

ReferenceTable<RealRow> reference_real_table(std::string_view file) {
  return parse(file, [](const json& j) {
    ReferenceTable<RealRow> table{j["source"], {}};
    for (const json& row : j.at("rows"))
      table.rows.push_back(
          {row_of_three(row)[0].get<double>(), real_cell(row[1]), real_cell(row[2])});
    return table;
  });
}

ReferenceCriticalValues reference_critical_values(std::string_view file) {
  return parse(file, [](const json& j) {
    ReferenceCriticalValues r;
    r.source = j["source"];
    r.lambda_s1 = j.at("lambda_s1").at("plus_minus").get<double>();
    r.lambda_s2 = j.at("lambda_s2").at("plus_minus").get<double>();
    r.v_d = j.at("v_d").get<double>();
    r.lambda_d = j.at("lambda_d").get<double>();
    r.v_w = j.at("v_w").get<double>();
    r.lambda_w_re = j.at("lambda_w").at("re").get<double>();
    r.lambda_w_im = j.at("lambda_w").at("im_plus_minus").get<double>();
    r.v_c = j.at("v_c").get<double>();
    r.lambda_c = j.at("lambda_c").get<double>();
    return r;
  });
}

const TestBicycles& test_bicycles() {
  static const TestBicycles bicycles = [] {
    TestBicycles out{{benchmark_bicycle(), simplified_benchmark_bicycle()}, {}};
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kData / "bicycles"))
      if (entry.path().extension() == ".txt" && entry.path().stem().string().find("LICENSE") != 0)
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files) {
      try {
        out.loaded.push_back(load_bicycle(file.string()));
      } catch (const ParameterError&) {
        out.refused.push_back(file.filename().string());
      }
    }
    return out;
  }();
  return bicycles;
}

const ParameterSet& test_bicycle(std::string_view name) {
  for (const ParameterSet& bicycle : test_bicycles().loaded)
    if (bicycle.name == name) return bicycle;
  throw std::runtime_error(std::string(name) + ": no such test bicycle");
}

}  // namespace whipple::test
