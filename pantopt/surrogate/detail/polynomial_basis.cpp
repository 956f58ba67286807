#include "pantopt/surrogate/detail/polynomial_basis.hpp"

namespace pantopt::surrogate::detail {

Eigen::Index polynomial_basis_size(Eigen::Index dim, int degree) {
  Eigen::Index size = 1;
  if (degree >= 1) size += dim;
  if (degree >= 2) size += dim * (dim + 1) / 2;
  return size;
}

Eigen::VectorXd polynomial_basis(const Eigen::VectorXd& u, int degree) {
  const Eigen::Index d = u.size();
  Eigen::VectorXd f(polynomial_basis_size(d, degree));
  Eigen::Index j = 0;
  f[j++] = 1.0;
  if (degree >= 1)
    for (Eigen::Index k = 0; k < d; ++k) f[j++] = u[k];
  if (degree >= 2)
    for (Eigen::Index k = 0; k < d; ++k)
      for (Eigen::Index l = k; l < d; ++l) f[j++] = u[k] * u[l];
  return f;
}

Eigen::MatrixXd polynomial_basis_jacobian(const Eigen::VectorXd& u, int degree) {
  const Eigen::Index d = u.size();
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(polynomial_basis_size(d, degree), d);
  Eigen::Index j = 1;
  if (degree >= 1)
    for (Eigen::Index k = 0; k < d; ++k) jac(j++, k) = 1.0;
  if (degree >= 2)
    for (Eigen::Index k = 0; k < d; ++k)
      for (Eigen::Index l = k; l < d; ++l) {
        jac(j, k) += u[l];
        jac(j, l) += u[k];
        ++j;
      }
  return jac;
}

Eigen::MatrixXd polynomial_design_matrix(const Eigen::MatrixXd& u, int degree) {
  Eigen::MatrixXd design(u.rows(), polynomial_basis_size(u.cols(), degree));
  for (Eigen::Index i = 0; i < u.rows(); ++i)
    design.row(i) = polynomial_basis(u.row(i).transpose(), degree).transpose();
  return design;
}

std::vector<std::string> polynomial_term_names(Eigen::Index dim, int degree) {
  auto x = [](Eigen::Index k) { return "x" + std::to_string(k + 1); };
  std::vector<std::string> names{"1"};
  if (degree >= 1)
    for (Eigen::Index k = 0; k < dim; ++k) names.push_back(x(k));
  if (degree >= 2)
    for (Eigen::Index k = 0; k < dim; ++k)
      for (Eigen::Index l = k; l < dim; ++l)
        names.push_back(k == l ? x(k) + "^2" : x(k) + "*" + x(l));
  return names;
}

}  // namespace pantopt::surrogate::detail
