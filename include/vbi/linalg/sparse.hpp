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
/// Views that bind to a Vector or to an Eigen::Map over foreign memory (SUNDIALS' N_Vector data)
/// without a copy.
using ConstVectorRef = Eigen::Ref<const Vector>;
using VectorRef = Eigen::Ref<Vector>;

}  // namespace vbi
