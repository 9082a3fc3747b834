#include "fits/dense_solvers.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace deckwake::fits {

Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& m) { return Eigen::EigenSolver<Eigen::MatrixXd>(m, /*computeEigenvectors=*/false).eigenvalues(); }

Eigendecomposition Eigendecompose(const Eigen::MatrixXd& m) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(m, /*computeEigenvectors=*/true);
  return {solver.eigenvalues(), solver.eigenvectors()};
}

ComplexVector9 LuSolve(const ComplexMatrix9& m, const ComplexVector9& b) { return m.partialPivLu().solve(b); }

ComplexMatrix9 LuInverse(const ComplexMatrix9& m) { return m.partialPivLu().inverse(); }

Eigen::MatrixXd FullPivLuSolve(const Eigen::MatrixXd& m, const Eigen::MatrixXd& b, int* rank) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(m);
  *rank = static_cast<int>(lu.rank());
  return lu.solve(b);
}

}  // namespace deckwake::fits
