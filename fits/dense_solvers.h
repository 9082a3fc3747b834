#pragma once
// The dense factorisations the fits spend their time in, Eigen's, behind plain functions in one
// translation unit: the real Schur form (Francis double-shift QR) for the closed pilot loop's modes
// and the linearised aircraft's, and the LU with partial pivoting of the pilot's 9x9 signal map.
//
// One place for them so that the sanitizer build can leave this third-party numerics uninstrumented
// (fits/CMakeLists.txt says why): their instantiations live here alone, and the matrices they read
// are built, and their results read, by instrumented code. Results are those of the same Eigen calls
// made in place, bit for bit.
#include <Eigen/Core>
#include <complex>

namespace deckwake::fits {

/// The eigenvalues of the square matrix `m`, in the order Eigen's real Schur form gives them.
Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& m);

/// The eigenvalues of `m` and its eigenvectors (column k belongs to values[k], unit 2-norm).
struct Eigendecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
};
Eigendecomposition Eigendecompose(const Eigen::MatrixXd& m);

/// The pilot's signal maps (fits/pilot_loop_analysis.h: nine loops) and their right-hand sides.
using ComplexMatrix9 = Eigen::Matrix<std::complex<double>, 9, 9>;
using ComplexVector9 = Eigen::Matrix<std::complex<double>, 9, 1>;

/// x with m x = b, and m^-1, by LU with partial pivoting.
ComplexVector9 LuSolve(const ComplexMatrix9& m, const ComplexVector9& b);
ComplexMatrix9 LuInverse(const ComplexMatrix9& m);

/// x with m x = b for a square real `m`, by LU with full pivoting; `rank` receives m's numerical rank.
Eigen::MatrixXd FullPivLuSolve(const Eigen::MatrixXd& m, const Eigen::MatrixXd& b, int* rank);

}  // namespace deckwake::fits
