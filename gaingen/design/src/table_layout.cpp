// The stored parts of the observer model's matrices (table_layout.hpp).
#include "srpctl/gaingen/table_layout.hpp"

#include <sstream>
#include <stdexcept>

namespace srpctl::gaingen {

namespace {

// The top-left rows x cols block of m, after checking that every other entry is exactly zero.
Eigen::MatrixXd stored_block(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols, const std::string& what,
                             const char* expected) {
  if (rows < 0 || cols < 0 || m.rows() < rows || m.cols() < cols) {
    std::ostringstream s;
    s << what << ": is " << m.rows() << "x" << m.cols() << ", smaller than the stored " << rows << "x" << cols
      << " block; expected " << expected;
    throw std::invalid_argument(s.str());
  }
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      if ((r >= rows || c >= cols) && !(m(r, c) == 0.0)) {
        std::ostringstream s;
        s.precision(17);
        s << what << ": entry (" << r << ", " << c << ") is " << m(r, c) << "; expected " << expected
          << " (the firmware tables do not store it: the step relies on it being 0, firmware gains.hpp)";
        throw std::invalid_argument(s.str());
      }
  return m.topLeftCorner(rows, cols);
}

}  // namespace

Eigen::MatrixXd phi_minus_i_plant_rows(const Eigen::MatrixXd& phi_minus_i, Eigen::Index n, const std::string& what) {
  return stored_block(phi_minus_i, n, phi_minus_i.cols(), what,
                      "Phi - I with zero disturbance rows (Phi = [[A_d, G_d], [0, I]]: constant disturbance states)");
}

Eigen::MatrixXd gamma_plant_rows(const Eigen::MatrixXd& gamma, Eigen::Index n, const std::string& what) {
  return stored_block(gamma, n, gamma.cols(), what,
                      "Gamma with zero disturbance rows (Gamma = [B_d; 0]: no command moves a disturbance state)");
}

Eigen::MatrixXd c_plant_columns(const Eigen::MatrixXd& c, Eigen::Index n, const std::string& what) {
  return stored_block(c, c.rows(), n, what,
                      "C with zero disturbance columns (C_z = [C 0]: the sensors see the plant states only)");
}

}  // namespace srpctl::gaingen
