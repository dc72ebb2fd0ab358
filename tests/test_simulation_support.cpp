#include "test_simulation_support.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "whipple/common/installation.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple::test {

validation::PaperSection8 section8_reference() {
  return validation::read_section8(whipple::data_directory() / "reference" / "benchmark_section8.json");
}

SimulationOptions section8_options() {
  const validation::PaperSection8 reference = section8_reference();
  SimulationOptions options;
  options.initial.phi = reference.phi;
  options.initial.delta = reference.delta;
  options.initial.theta_R = reference.theta_R;
  options.initial.phi_dot = reference.phi_dot;
  options.initial.delta_dot = reference.delta_dot;
  options.initial.v = reference.v;
  options.duration = reference.duration;
  return options;
}

SimulationOptions three_second_run(const InitialConditions& start, double rtol, double atol, Integrator integrator) {
  SimulationOptions options;
  options.initial = start;
  options.duration = 3.0;
  options.rtol = rtol;
  options.atol = atol;
  options.integrator = integrator;
  return options;
}

double prony_weave_frequency(const Trajectory& trajectory, std::size_t stride) {
  std::vector<const TrajectorySample*> x;
  for (std::size_t k = 0; k < trajectory.size(); k += stride) x.push_back(&trajectory[k]);
  if (x.size() < 8) throw std::runtime_error("too few samples for Prony's method");
  const auto rows = static_cast<Eigen::Index>(2 * (x.size() - 4));
  Eigen::MatrixXd A(rows, 4);
  Eigen::VectorXd b(rows);
  Eigen::Index r = 0;
  for (const int coordinate : {kPhi, kDelta}) {
    for (std::size_t k = 0; k + 4 < x.size(); ++k, ++r) {
      for (int j = 0; j < 4; ++j) A(r, j) = x[k + j]->q[coordinate];
      b(r) = x[k + 4]->q[coordinate];
    }
  }
  const Eigen::Vector4d a = A.colPivHouseholderQr().solve(b);
  Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();  // z^4 = a3 z^3 + a2 z^2 + a1 z + a0
  companion.row(0) << a(3), a(2), a(1), a(0);
  companion.bottomLeftCorner<3, 3>().setIdentity();
  const double h = x[1]->t - x[0]->t;
  double omega = 0.0;
  const std::optional<Eigen::Vector4cd> roots = eigenvalues_4x4(companion);
  if (!roots) throw std::runtime_error("Prony's method: no eigenvalues of the companion matrix");
  for (const std::complex<double>& z : *roots) {
    omega = std::max(omega, std::arg(z) / h);
  }
  return omega;
}

}  // namespace whipple::test
