// The paper's printed values the validation compares with, as read from data/reference/
// (each file names its equation or table; nothing here is typed in).
#pragma once

#include <complex>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "whipple/common/error.hpp"

namespace whipple::validation {

/// A reference file that is missing or does not have the expected layout.
class ReferenceDataError : public InputError {
 public:
  using InputError::InputError;
};

/// M, C1, K0, K2 of (5.3) as printed: (6.1)-(6.4), or supplementary section 5.
struct PaperMatrices {
  std::string source;  ///< the equation or section the file names
  Eigen::Matrix2d M, C1, K0, K2;
};

/// Table 2 (a): the characteristic speeds and eigenvalues of the benchmark bicycle.
struct PaperCharacteristicValues {
  std::string source;
  double lambda_s1{};    ///< v = 0: lambda = +-lambda_s1 [1/s]
  double lambda_s2{};    ///< v = 0: lambda = +-lambda_s2 [1/s]
  double v_d{};          ///< speed of the double root [m/s]
  double lambda_d{};     ///< the double root [1/s]
  double v_w{};          ///< weave speed [m/s]
  double lambda_w_re{};  ///< Re of the weave root at v_w (printed 0) [1/s]
  double lambda_w_im{};  ///< Im of the weave root at v_w [1/s]
  double v_c{};          ///< capsize speed [m/s]
  double lambda_c{};     ///< the capsize root at v_c (printed 0) [1/s]
};

/// One speed of an eigenvalue table: Table 2 (b)(c), or Tables 3 and 4.
struct PaperEigenvalueRow {
  double v{};                                 ///< forward speed [m/s]
  std::optional<std::complex<double>> weave;  ///< Re, Im of the weave root; none at v = 0
  double capsize{};                           ///< the capsize root [1/s]
  double castering{};                         ///< the castering root [1/s]
  bool plus_minus{};                          ///< printed as +-|root| (Table 4, v = 0): both signs are roots
};

/// The eigenvalues of one bicycle at v = 0, 1, ..., 10 m/s.
struct PaperEigenvalueTable {
  std::string weave_source;  ///< e.g. "Table 2 (b)"
  std::string real_source;   ///< e.g. "Table 2 (c)"
  std::vector<PaperEigenvalueRow> rows;
};

/// Section 8 and the caption of Figure 4: the nonlinear energy run, as printed.
struct PaperSection8 {
  std::string source;
  double phi{}, delta{}, theta_R{};  ///< initial coordinates [rad]
  double phi_dot{}, delta_dot{};     ///< initial lean and steer rates [rad/s]
  double v{};                        ///< initial forward speed [m/s]
  double duration{};                 ///< [s]
  double speed_up{};                 ///< "about 0.022 m/s"
  double period{};                   ///< "approximately T_0 = 1.60 s"
  double linearized_period{};        ///< "the 1.622 s from the linearized stability analysis"
};

/// Everything the sections compare with.
struct PaperValues {
  PaperMatrices benchmark_matrices;             ///< (6.1)-(6.4)
  PaperMatrices simplified_matrices;            ///< supplementary section 5
  PaperCharacteristicValues characteristic;     ///< Table 2 (a)
  PaperEigenvalueTable benchmark_eigenvalues;   ///< Table 2 (b), (c)
  PaperEigenvalueTable simplified_eigenvalues;  ///< Tables 3 and 4
  PaperSection8 section8;                       ///< section 8, Figure 4
};

/// Reads the reference files of `directory` (data/reference) with the readers below.
/// @throws ReferenceDataError naming the file's path and the field that is missing or malformed.
PaperValues read_paper_values(const std::filesystem::path& directory);

/// The readers of single files (benchmark_matrices.json, benchmark_table2a.json, ...), for
/// callers that need one table. @throws ReferenceDataError as read_paper_values.
PaperMatrices read_paper_matrices(const std::filesystem::path& file);
PaperCharacteristicValues read_characteristic_values(const std::filesystem::path& file);
/// The weave table (v, Re, Im) joined row by row with the real-root table of the same speeds.
PaperEigenvalueTable read_eigenvalue_table(const std::filesystem::path& weave_file,
                                           const std::filesystem::path& real_file);
PaperSection8 read_section8(const std::filesystem::path& file);

/// The same readers on streams that hold a file's text; `source` names it in the messages.
PaperMatrices read_paper_matrices(std::istream& in, const std::string& source);
PaperCharacteristicValues read_characteristic_values(std::istream& in, const std::string& source);
PaperEigenvalueTable read_eigenvalue_table(std::istream& weave, const std::string& weave_source, std::istream& real,
                                           const std::string& real_source);
PaperSection8 read_section8(std::istream& in, const std::string& source);

}  // namespace whipple::validation
