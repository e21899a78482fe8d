#pragma once

/**
 * @file
 * @brief The influence matrix [B] of the half-space surface grid: {u} = [B]{p}
 * for piecewise-constant tractions, displacements collocated at the cell
 * centres (paper, Section 4, example 1).
 *
 * B depends on cell offsets only (Toeplitz in each direction), so it is
 * applied as a discrete convolution: zero-padded to 2M x 2M, which makes the
 * circular convolution of the FFT the exact linear one (no wrap-around).
 * Storage is O(M^2); the dense path is the test reference for small M.
 *
 * On a periodic half-space (the grid one period of a surface that repeats in
 * x1 and x2) the normal block is the spectral one instead, u(q) = C p(q) / |q|
 * on the grid's own frequencies, no padding: doc/theory.md section 12.
 */

#include <dualcontact/engine/halfspace/surface_grid.h>
#include <dualcontact/engine/halfspace/surface_pair.h>

#include <deal.II/lac/full_matrix.h>

#include <complex>
#include <memory>
#include <vector>

namespace dualcontact
{
  /** @brief Which traction and displacement components take part. */
  enum class InfluenceComponents
  {
    normal_only, ///< u_z from p_z: all a frictionless normal-gap scene needs
    all ///< the full 3N x 3N matrix with the normal-tangential coupling
  };

  /**
   * @brief How FFTW makes its plans. estimate: from the sizes alone, so that
   * identical runs give identical results to the last bit; measure: by
   * timing candidates, faster transforms (about 1.6 times at M = 512 on the
   * development machine) whose rounding may differ between runs.
   */
  enum class FftPlanning
  {
    estimate,
    measure
  };

  /** @brief Applies [B] to a vector of cell tractions. */
  class InfluenceOperator
  {
  public:
    /**
     * @p use_fft selects the convolution path; otherwise a dense matrix of
     * (n_components N)^2 entries is stored. @p fft_threads: how many
     * threads each transform uses (FFTW's threads; 1 on an MPI run with a
     * rank per core). @p pair: the body and the stamp whose relative
     * displacement [B] gives.
     */
    InfluenceOperator(const SurfaceGrid &grid, const SurfacePair &pair, InfluenceComponents components,
                      bool use_fft, FftPlanning planning = FftPlanning::estimate,
                      unsigned int fft_threads = 1, bool periodic = false);
    ~InfluenceOperator();

    /** 1 (z only) or 3 (x, y, z). */
    unsigned int n_components() const { return components.size(); }

    /** The axis (0, 1, 2) of local component @p c. */
    unsigned int axis(unsigned int c) const { return components[c]; }

    /**
     * @brief The periodic operator's response to a uniform pressure: the
     * mean displacement is that much times the mean pressure (the spring
     * of the longest wavelength, L C / (2 pi), that gives the approach a
     * meaning; doc/theory.md section 12). 0 on a free half-space.
     */
    double mean_compliance() const { return zero_mode; }

    bool is_periodic() const { return periodic; }

    /**
     * @brief u = B t. Vectors hold n_components() blocks of n_cells values:
     * entry c * N + k is component axis(c) at cell k.
     */
    void vmult(Vector<double> &u, const Vector<double> &t) const;

    /**
     * @brief t ~ B_zz^{-1} u, the normal block's approximate inverse: the
     * same zero padding read as a 2M-periodic grid makes the block a
     * circulant C, whose inverse the FFT applies exactly; t = E^T C^{-1} E u
     * (E: pad, E^T: cut). B_zz = E^T C E, so this is the inverse of the
     * whole circulant cut to the grid: symmetric positive definite, and
     * spectrally close to B_zz^{-1} on any subset of the grid (the gap is
     * the zero-extension's missing energy, about log M; doc/theory.md
     * section 6). The preconditioner of the half-space conjugate gradients.
     * Built on first use; it shares the convolution's transform buffer.
     */
    void apply_normal_inverse(Vector<double> &t, const Vector<double> &u) const;

    /** @brief The coefficient of B for (field cell, component) from (source cell, component). */
    double coefficient(unsigned int alpha, unsigned int field_cell,
                       unsigned int beta, unsigned int source_cell) const;

    /** @brief The assembled matrix (for tests and small M). */
    dealii::FullMatrix<double> assemble_dense() const;

    bool uses_fft() const { return fft != nullptr; }

    /** @brief Bytes held by the operator (matrix or spectra plus work arrays). */
    std::size_t memory_consumption() const;

    /**
     * @brief What memory_consumption() will be for an M x M grid with
     * @p n_components components, before anything is allocated: the scene
     * is told before it waits, and refused clearly if it cannot have it.
     */
    static std::size_t estimated_bytes(unsigned int cells_per_side, unsigned int n_components,
                                       bool use_fft, bool periodic = false);

  private:
    struct Transforms;
    struct FftData;

    const SurfaceGrid          grid;
    const SurfacePair          pair;
    std::vector<unsigned int>  components;
    const bool                 periodic;
    double                     zero_mode = 0; ///< mean_compliance()
    dealii::FullMatrix<double> dense;
    std::unique_ptr<FftData>   fft;
    /** The padded grid's buffer and plans; on the dense path made on first use of the inverse. */
    mutable std::unique_ptr<Transforms> transforms;
    mutable std::vector<double>         normal_spectrum; ///< the dense path's, for the inverse
    mutable double                      normal_floor = 0;

    void setup_fft(FftPlanning planning, unsigned int threads);
    void setup_transforms(FftPlanning planning, unsigned int threads) const;
    /** The padded grid holding @p values (M x M) in its corner, transformed into @p out in place. */
    void transform_grid(const double *values, double (*out)[2]) const; // out: FFTW's fftw_complex array
    /** The buffer's spectrum back to the grid: @p values = @p scale times the M x M corner. */
    void transform_back(double *values, double scale) const;
    /** Block (a, b)'s spectrum, its real or (@p imaginary) its imaginary part. */
    std::vector<double> kernel_spectrum(unsigned int a, unsigned int b, bool &imaginary) const;
    /** The periodic normal block's spectrum C / |q|, the mean mode mean_compliance(). */
    std::vector<double> periodic_spectrum();
    void vmult_fft(Vector<double> &u, const Vector<double> &t) const;
  };
} // namespace dualcontact
