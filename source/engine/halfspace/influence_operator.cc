#include <dualcontact/engine/halfspace/kernels.h>
#include <dualcontact/engine/halfspace/influence_operator.h>

#include <new>

#include <fftw3.h>

#include <algorithm>
#include <cstring>

namespace dualcontact
{
  /**
   * Spectra of the kernel blocks on the padded 2M x 2M grid, and the work
   * arrays and plans reused by every application.
   */
  struct InfluenceOperator::FftData
  {
    unsigned int n; ///< padded size 2M
    unsigned int n_complex; ///< n * (n/2 + 1)
    /**
     * The forward transforms' input: the grid's values in its first M x M
     * corner, zeros elsewhere that stay zero (r2c keeps its input), so no
     * application clears 4 M^2 values.
     */
    double *padded_input = nullptr;
    /** spectrum[a * nc + b]: block (a, b), a and b local component indices. */
    std::vector<fftw_complex *> spectrum;
    double                     *real_work = nullptr;
    std::vector<fftw_complex *> traction_spectra;
    fftw_complex               *sum_spectrum = nullptr;
    fftw_plan                   forward{}, backward{};

    ~FftData()
    {
      for (auto *s : spectrum)
        fftw_free(s);
      for (auto *s : traction_spectra)
        fftw_free(s);
      fftw_free(sum_spectrum);
      fftw_free(real_work);
      fftw_free(padded_input);
      if (forward)
        fftw_destroy_plan(forward);
      if (backward)
        fftw_destroy_plan(backward);
    }
  };

  /**
   * The normal block's circulant inverse: 1 / spectrum on the padded grid.
   * The work arrays and plans are the convolution's when it has them (the
   * two are never used at once), else its own (the dense path, small M).
   */
  struct InfluenceOperator::InverseData
  {
    unsigned int        n, n_complex;
    std::vector<double> reciprocal; ///< 1 / (n^2 C-hat), the scale folded in
    double             *real_work = nullptr;
    double             *input     = nullptr; ///< zero outside the grid's corner
    fftw_complex       *spectrum  = nullptr;
    fftw_plan           forward{}, backward{};
    bool                owns = false;

    ~InverseData()
    {
      if (!owns)
        return;
      fftw_free(real_work);
      fftw_free(input);
      fftw_free(spectrum);
      fftw_destroy_plan(forward);
      fftw_destroy_plan(backward);
    }
  };

  InfluenceOperator::InfluenceOperator(const SurfaceGrid &grid,
                                       const SurfacePair  &pair,
                                       const InfluenceComponents which,
                                       const bool         use_fft,
                                       const FftPlanning  planning,
                                       const unsigned int fft_threads)
    : grid(grid)
    , pair(pair)
  {
    if (which == InfluenceComponents::normal_only)
      components = {2};
    else
      components = {0, 1, 2};

    if (use_fft)
      setup_fft(planning, fft_threads);
    else
      dense = assemble_dense();
  }

  InfluenceOperator::~InfluenceOperator() = default;

  double InfluenceOperator::coefficient(const unsigned int alpha,
                                        const unsigned int field_cell,
                                        const unsigned int beta,
                                        const unsigned int source_cell) const
  {
    const dealii::Tensor<1, 2> d = grid.centre(field_cell) - grid.centre(source_cell);
    const double   a = 0.5 * grid.cell_size();
    return pair.rectangle_load(alpha, beta, d[0], d[1], a, a);
  }

  dealii::FullMatrix<double> InfluenceOperator::assemble_dense() const
  {
    const unsigned int         n = grid.n_cells(), nc = n_components();
    dealii::FullMatrix<double> b(nc * n, nc * n);
    for (unsigned int a = 0; a < nc; ++a)
      for (unsigned int c = 0; c < nc; ++c)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            b(a * n + i, c * n + j) = coefficient(axis(a), i, axis(c), j);
    return b;
  }

  std::size_t InfluenceOperator::estimated_bytes(const unsigned int m, const unsigned int nc,
                                                 const bool use_fft)
  {
    const std::size_t cells = std::size_t(m) * m;
    if (!use_fft) // in doubles: (3 M^2)^2 entries overflow 64 bits for M beyond 2^15
      return std::size_t(std::min(double(sizeof(double)) * nc * nc * double(cells) * double(cells), 1e19));
    const std::size_t n = 2 * std::size_t(m), n_complex = n * (n / 2 + 1);
    // nc^2 kernel spectra, nc traction spectra (none for one component),
    // the sum spectrum, the real work and input arrays.
    return sizeof(fftw_complex) * n_complex * (nc * nc + (nc > 1 ? nc : 0) + 1) +
           2 * sizeof(double) * n * n;
  }

  namespace
  {
    /**
     * The thread count FFTW gives the plans made next; its thread support
     * is started once, on first use.
     */
    void use_fftw_threads(const unsigned int threads)
    {
      static bool started = false;
      if (threads > 1 && !started)
        started = fftw_init_threads() != 0;
      if (started)
        fftw_plan_with_nthreads(int(threads));
    }

    /** FFTW's allocators return null when memory runs out: say so, not segfault. */
    template <typename T>
    T checked(T p)
    {
      if (p == nullptr)
        throw std::bad_alloc();
      return p;
    }
  } // namespace

  void InfluenceOperator::setup_fft(const FftPlanning planning, const unsigned int threads)
  {
    fft              = std::make_unique<FftData>();
    const unsigned m = grid.cells_per_side(), n = 2 * m, nc = n_components();
    fft->n           = n;
    fft->n_complex   = n * (n / 2 + 1);
    fft->real_work   = checked(fftw_alloc_real(n * n));
    fft->padded_input = checked(fftw_alloc_real(n * n));
    std::fill(fft->padded_input, fft->padded_input + n * n, 0.);
    fft->sum_spectrum = checked(fftw_alloc_complex(fft->n_complex));
    // One component multiplies its spectrum in place: no array of its own.
    for (unsigned int c = 0; nc > 1 && c < nc; ++c)
      fft->traction_spectra.push_back(checked(fftw_alloc_complex(fft->n_complex)));

    // Plans are made once, for these arrays. FFTW_ESTIMATE keeps the result
    // independent of timing measurements (reproducible to the last bit);
    // FFTW_MEASURE times candidate plans, so their rounding may differ.
    // MEASURE overwrites the arrays it plans on: the zeros are set after.
    const unsigned flags = planning == FftPlanning::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    use_fftw_threads(threads);
    fft->forward  = checked(fftw_plan_dft_r2c_2d(n, n, fft->padded_input, fft->sum_spectrum, flags));
    fft->backward = checked(fftw_plan_dft_c2r_2d(n, n, fft->sum_spectrum, fft->real_work, flags));
    use_fftw_threads(1);
    std::fill(fft->padded_input, fft->padded_input + n * n, 0.);

    // Kernel of block (a, b) at offset (di, dj), stored at the circular
    // position (di mod n, dj mod n). Row-major: index (row = dj, col = di).
    const double h = grid.cell_size(), half = 0.5 * h;
    for (unsigned int a = 0; a < nc; ++a)
      for (unsigned int b = 0; b < nc; ++b)
        {
          std::fill(fft->real_work, fft->real_work + n * n, 0.);
          for (int dj = -int(m) + 1; dj < int(m); ++dj)
            for (int di = -int(m) + 1; di < int(m); ++di)
              {
                const unsigned int row = (dj + n) % n, col = (di + n) % n;
                fft->real_work[row * n + col] =
                  pair.rectangle_load(axis(a), axis(b), di * h, dj * h, half, half);
              }
          auto *s = checked(fftw_alloc_complex(fft->n_complex));
          fftw_execute_dft_r2c(fft->forward, fft->real_work, s);
          fft->spectrum.push_back(s);
        }
  }

  void InfluenceOperator::setup_inverse() const
  {
    const unsigned int m = grid.cells_per_side();
    inverse            = std::make_unique<InverseData>();
    InverseData &d     = *inverse;
    d.n                = 2 * m;
    d.n_complex        = d.n * (d.n / 2 + 1);
    const unsigned int n = d.n;
    if (fft)
      {
        d.real_work = fft->real_work;
        d.input     = fft->padded_input;
        d.spectrum  = fft->sum_spectrum;
        d.forward   = fft->forward;
        d.backward  = fft->backward;
      }
    else
      {
        d.owns      = true;
        d.real_work = checked(fftw_alloc_real(n * n));
        d.input     = checked(fftw_alloc_real(n * n));
        d.spectrum  = checked(fftw_alloc_complex(d.n_complex));
        d.forward   = checked(fftw_plan_dft_r2c_2d(n, n, d.input, d.spectrum, FFTW_ESTIMATE));
        std::fill(d.input, d.input + n * n, 0.);
        d.backward  = checked(fftw_plan_dft_c2r_2d(n, n, d.spectrum, d.real_work, FFTW_ESTIMATE));
      }
    // The normal block's spectrum: the convolution's own when it has one
    // (block z-z), else the kernel laid out as in setup_fft(). The
    // kernel is even, so the spectrum is real; it is positive (a
    // positive, decreasing kernel), the floor only guards rounding.
    if (fft)
      {
        const unsigned int zz = (n_components() - 1) * (n_components() + 1);
        std::memcpy(d.spectrum, fft->spectrum[zz], sizeof(fftw_complex) * d.n_complex);
      }
    else
      {
        const double h = grid.cell_size();
        std::fill(d.real_work, d.real_work + n * n, 0.);
        for (int dj = -int(m) + 1; dj < int(m); ++dj)
          for (int di = -int(m) + 1; di < int(m); ++di)
            d.real_work[((dj + n) % n) * n + (di + n) % n] =
              pair.rectangle_load(2, 2, di * h, dj * h, 0.5 * h, 0.5 * h);
        fftw_execute_dft_r2c(d.forward, d.real_work, d.spectrum);
      }
    double largest = 0;
    for (unsigned int q = 0; q < d.n_complex; ++q)
      largest = std::max(largest, d.spectrum[q][0]);
    d.reciprocal.resize(d.n_complex);
    for (unsigned int q = 0; q < d.n_complex; ++q)
      d.reciprocal[q] = 1. / (double(n) * n * std::max(d.spectrum[q][0], 1e-12 * largest));
  }

  void InfluenceOperator::apply_normal_inverse(Vector<double> &t, const Vector<double> &u) const
  {
    const unsigned int m = grid.cells_per_side(), cells = grid.n_cells();
    AssertDimension(u.size(), cells);
    if (!inverse)
      setup_inverse();
    const InverseData &d = *inverse;
    const unsigned int n = d.n;
    for (unsigned int j = 0; j < m; ++j)
      std::memcpy(d.input + j * n, u.begin() + j * m, m * sizeof(double));
    fftw_execute_dft_r2c(d.forward, d.input, d.spectrum);
    for (unsigned int q = 0; q < d.n_complex; ++q)
      d.spectrum[q][0] *= d.reciprocal[q], d.spectrum[q][1] *= d.reciprocal[q];
    fftw_execute_dft_c2r(d.backward, d.spectrum, d.real_work);
    t.reinit(cells);
    for (unsigned int j = 0; j < m; ++j)
      std::memcpy(t.begin() + j * m, d.real_work + j * n, m * sizeof(double));
  }

  void InfluenceOperator::vmult(Vector<double> &u, const Vector<double> &t) const
  {
    const unsigned int size = n_components() * grid.n_cells();
    AssertDimension(t.size(), size);
    u.reinit(size);
    if (fft)
      vmult_fft(u, t);
    else
      dense.vmult(u, t);
  }

  void InfluenceOperator::vmult_fft(Vector<double> &u, const Vector<double> &t) const
  {
    const unsigned int m = grid.cells_per_side(), n = fft->n, nc = n_components();
    const unsigned int cells = grid.n_cells();
    const auto traction_spectrum = [&](const unsigned int b) {
      return nc == 1 ? fft->sum_spectrum : fft->traction_spectra[b];
    };

    for (unsigned int b = 0; b < nc; ++b)
      {
        for (unsigned int j = 0; j < m; ++j)
          std::memcpy(fft->padded_input + j * n, t.begin() + b * cells + j * m,
                      m * sizeof(double));
        fftw_execute_dft_r2c(fft->forward, fft->padded_input, traction_spectrum(b));
      }

    const double scale = 1. / (double(n) * n);
    for (unsigned int a = 0; a < nc; ++a)
      {
        fftw_complex *sum = fft->sum_spectrum;
        for (unsigned int b = 0; b < nc; ++b)
          {
            const fftw_complex *k = fft->spectrum[a * nc + b];
            const fftw_complex *s = traction_spectrum(b); // may be sum itself: read first
            for (unsigned int q = 0; q < fft->n_complex; ++q)
              {
                const double re = k[q][0] * s[q][0] - k[q][1] * s[q][1];
                const double im = k[q][0] * s[q][1] + k[q][1] * s[q][0];
                if (b == 0)
                  sum[q][0] = re, sum[q][1] = im;
                else
                  sum[q][0] += re, sum[q][1] += im;
              }
          }
        fftw_execute_dft_c2r(fft->backward, sum, fft->real_work);
        for (unsigned int j = 0; j < m; ++j)
          for (unsigned int i = 0; i < m; ++i)
            u[a * cells + j * m + i] = scale * fft->real_work[j * n + i];
      }
  }

  std::size_t InfluenceOperator::memory_consumption() const
  {
    if (!fft)
      return dense.memory_consumption();
    const std::size_t complex_arrays = fft->spectrum.size() + fft->traction_spectra.size() + 1;
    return complex_arrays * fft->n_complex * sizeof(fftw_complex) +
           2 * std::size_t(fft->n) * fft->n * sizeof(double) +
           (inverse ? inverse->reciprocal.size() * sizeof(double) : 0);
  }
} // namespace dualcontact
