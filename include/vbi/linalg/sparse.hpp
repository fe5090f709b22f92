#pragma once
/// \file
/// The sparse and dense types used across vbi.

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace vbi {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;  ///< CHOLMOD's int indices
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Index = Eigen::Index;

}  // namespace vbi
