#pragma once
// A non-owning cholmod_sparse view of a compressed column-major Eigen matrix, for the CHOLMOD and
// SuiteSparseQR calls of src/ (private: the public headers keep CHOLMOD's types out).

#include <cholmod.h>

#include <Eigen/SparseCore>
#include <cassert>
#include <cstddef>

namespace vbi {

/// stype 1: CHOLMOD reads the upper triangle of a symmetric matrix; 0: the whole matrix. The
/// index type is Eigen's (int, or SuiteSparse_long for the 64-bit interfaces SuiteSparseQR takes).
template <class StorageIndex>
cholmod_sparse cholmod_view(const Eigen::SparseMatrix<double, Eigen::ColMajor, StorageIndex>& m,
                            int stype) {
  static_assert(
      sizeof(StorageIndex) == sizeof(int) || sizeof(StorageIndex) == sizeof(SuiteSparse_long),
      "CHOLMOD takes int or SuiteSparse_long indices");
  assert(m.isCompressed());
  cholmod_sparse view{};
  view.nrow = static_cast<std::size_t>(m.rows());
  view.ncol = static_cast<std::size_t>(m.cols());
  view.nzmax = static_cast<std::size_t>(m.nonZeros());
  view.p = const_cast<StorageIndex*>(m.outerIndexPtr());
  view.i = const_cast<StorageIndex*>(m.innerIndexPtr());
  view.x = const_cast<double*>(m.valuePtr());
  view.stype = stype;
  view.itype = sizeof(StorageIndex) == sizeof(int) ? CHOLMOD_INT : CHOLMOD_LONG;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  return view;
}

}  // namespace vbi
