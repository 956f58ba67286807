// Polynomial basis (internal): the full polynomial of degree 0, 1 or 2 in d inputs, shared by the
// least-squares surrogates and the Kriging trend. Order: 1, u_1..u_d, then u_k*u_l for k <= l.
//
//   Eigen::VectorXd f = polynomial_basis(u, 2);            // size polynomial_basis_size(d, 2)
//   Eigen::MatrixXd J = polynomial_basis_jacobian(u, 2);   // J(j, k) = d f_j / d u_k
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace pantopt::surrogate::detail {

Eigen::Index polynomial_basis_size(Eigen::Index dim, int degree);
Eigen::VectorXd polynomial_basis(const Eigen::VectorXd& u, int degree);
Eigen::MatrixXd polynomial_basis_jacobian(const Eigen::VectorXd& u, int degree);
Eigen::MatrixXd polynomial_design_matrix(const Eigen::MatrixXd& u, int degree);  // rows f(u_i)'
// Term names in the same order: "1", "x1", "x1^2", "x1*x2".
std::vector<std::string> polynomial_term_names(Eigen::Index dim, int degree);

}  // namespace pantopt::surrogate::detail
