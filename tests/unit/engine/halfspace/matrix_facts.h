#pragma once

// Facts of an assembled influence matrix that several tests assert.

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <algorithm>
#include <cmath>

namespace test
{
  /** max |B_ij - B_ji| over max |B_ij|. */
  inline double relative_asymmetry(const dealii::FullMatrix<double> &b)
  {
    double asymmetry = 0, largest = 0;
    for (unsigned i = 0; i < b.m(); ++i)
      for (unsigned j = 0; j < b.n(); ++j)
        {
          asymmetry = std::max(asymmetry, std::abs(b(i, j) - b(j, i)));
          largest   = std::max(largest, std::abs(b(i, j)));
        }
    return asymmetry / largest;
  }

  /** The smallest real part of B's eigenvalues. */
  inline double smallest_eigenvalue(const dealii::FullMatrix<double> &b)
  {
    dealii::LAPACKFullMatrix<double> lapack(b.m());
    lapack = b;
    lapack.compute_eigenvalues();
    double lambda_min = 1e300;
    for (unsigned i = 0; i < b.m(); ++i)
      lambda_min = std::min(lambda_min, lapack.eigenvalue(i).real());
    return lambda_min;
  }
} // namespace test
