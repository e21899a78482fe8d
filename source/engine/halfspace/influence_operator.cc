#include <dualcontact/engine/halfspace/kernels.h>
#include <dualcontact/engine/halfspace/influence_operator.h>

#include <new>
#include <stdexcept>

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace dualcontact
{
  /**
   * The padded 2M x 2M transforms, done in place on FFTW's layout for them:
   * a real array of n rows of 2 (n/2 + 1) doubles (the last two of a row
   * unused) that the forward transform turns into the n (n/2 + 1) complex
   * spectrum. One such array serves every transform of an application, so
   * [B] holds no separate input, output and spectrum copies of the grid.
   */
  struct InfluenceOperator::Transforms
  {
    unsigned int  n; ///< padded size 2M
    unsigned int  n_complex; ///< n (n/2 + 1)
    fftw_complex *buffer = nullptr;
    fftw_plan     forward{}, backward{};

    unsigned int row_stride() const { return 2 * (n / 2 + 1); } ///< doubles per real row
    double      *real(fftw_complex *a) const { return reinterpret_cast<double *>(a); }

    ~Transforms()
    {
      if (forward)
        fftw_destroy_plan(forward);
      if (backward)
        fftw_destroy_plan(backward);
      fftw_free(buffer);
    }
  };

  /**
   * The kernel blocks' spectra. A block's kernel is even or odd in each
   * offset direction, so its spectrum is purely real (even in both, or odd
   * in both) or purely imaginary (odd in one): one double per frequency
   * holds it, with the flag that says which.
   */
  struct InfluenceOperator::FftData
  {
    std::vector<std::vector<double>> spectrum; ///< [a * nc + b]: block (a, b)
    std::vector<bool>                imaginary; ///< whether block (a, b)'s spectrum is i times it
    /** The traction components' spectra (three components only; one is transformed in the buffer). */
    std::vector<fftw_complex *> traction_spectra;

    ~FftData()
    {
      for (auto *s : traction_spectra)
        fftw_free(s);
    }
  };

  InfluenceOperator::InfluenceOperator(const SurfaceGrid &grid,
                                       const SurfacePair  &pair,
                                       const InfluenceComponents which,
                                       const bool         use_fft,
                                       const FftPlanning  planning,
                                       const unsigned int fft_threads,
                                       const bool         periodic)
    : grid(grid)
    , pair(pair)
    , periodic(periodic)
  {
    if (which == InfluenceComponents::normal_only)
      components = {2};
    else
      components = {0, 1, 2};
    if (periodic && which != InfluenceComponents::normal_only)
      throw std::invalid_argument("the periodic half-space has the normal block of [B] only "
                                  "(the scene check refuses friction on it)");

    // The periodic block is defined by its spectrum: it is applied by FFT.
    if (use_fft || periodic)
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
    if (periodic) // defined by its spectrum: a column of the operator (tests, small M)
      {
        Vector<double> unit(grid.n_cells()), column;
        unit[source_cell] = 1;
        vmult(column, unit);
        return column[field_cell];
      }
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
                                                 const bool use_fft, const bool periodic)
  {
    const std::size_t cells = std::size_t(m) * m;
    if (!use_fft && !periodic) // in doubles: (3 M^2)^2 entries overflow 64 bits for M beyond 2^15
      return std::size_t(std::min(double(sizeof(double)) * nc * nc * double(cells) * double(cells), 1e19));
    const std::size_t n = (periodic ? 1 : 2) * std::size_t(m), n_complex = n * (n / 2 + 1);
    // The transform buffer, nc traction spectra (none for one component),
    // and nc^2 kernel spectra of one double per frequency.
    return sizeof(fftw_complex) * n_complex * (1 + (nc > 1 ? nc : 0)) + sizeof(double) * n_complex * nc * nc;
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

  void InfluenceOperator::setup_transforms(const FftPlanning planning, const unsigned int threads) const
  {
    transforms       = std::make_unique<Transforms>();
    Transforms &t    = *transforms;
    t.n              = (periodic ? 1 : 2) * grid.cells_per_side(); // no padding on a period
    t.n_complex      = t.n * (t.n / 2 + 1);
    t.buffer         = checked(fftw_alloc_complex(t.n_complex));
    // Plans are made once, in place on the buffer. FFTW_ESTIMATE keeps the
    // result independent of timing measurements (reproducible to the last
    // bit); FFTW_MEASURE times candidate plans, so their rounding may
    // differ. Every application fills the buffer afresh.
    const unsigned flags = planning == FftPlanning::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    use_fftw_threads(threads);
    t.forward  = checked(fftw_plan_dft_r2c_2d(t.n, t.n, t.real(t.buffer), t.buffer, flags));
    t.backward = checked(fftw_plan_dft_c2r_2d(t.n, t.n, t.buffer, t.real(t.buffer), flags));
    use_fftw_threads(1);
  }

  void InfluenceOperator::transform_grid(const double *values, fftw_complex *out) const // fftw_complex is double[2]
  {
    const Transforms  &t = *transforms;
    const unsigned int m = grid.cells_per_side(), stride = t.row_stride();
    double            *real = t.real(out);
    std::fill(real, real + std::size_t(t.n) * stride, 0.);
    for (unsigned int j = 0; j < m; ++j)
      std::memcpy(real + std::size_t(j) * stride, values + std::size_t(j) * m, m * sizeof(double));
    fftw_execute_dft_r2c(t.forward, real, out);
  }

  void InfluenceOperator::transform_back(double *values, const double scale) const
  {
    const Transforms  &t = *transforms;
    const unsigned int m = grid.cells_per_side(), stride = t.row_stride();
    double            *real = t.real(t.buffer);
    fftw_execute_dft_c2r(t.backward, t.buffer, real);
    for (unsigned int j = 0; j < m; ++j)
      for (unsigned int i = 0; i < m; ++i)
        values[std::size_t(j) * m + i] = scale * real[std::size_t(j) * stride + i];
  }

  std::vector<double> InfluenceOperator::kernel_spectrum(const unsigned int a, const unsigned int b,
                                                         bool &imaginary) const
  {
    // Kernel of block (a, b) at offset (di, dj), stored at the circular
    // position (di mod n, dj mod n). Row-major: index (row = dj, col = di).
    const Transforms &t = *transforms;
    const int         m = grid.cells_per_side(), n = t.n, stride = t.row_stride();
    const double      h = grid.cell_size(), half = 0.5 * h;
    double           *real = t.real(t.buffer);
    std::fill(real, real + std::size_t(n) * stride, 0.);
    for (int dj = -m + 1; dj < m; ++dj)
      for (int di = -m + 1; di < m; ++di)
        real[std::size_t((dj + n) % n) * stride + (di + n) % n] =
          pair.rectangle_load(axis(a), axis(b), di * h, dj * h, half, half);
    fftw_execute_dft_r2c(t.forward, real, t.buffer);
    double largest_re = 0, largest_im = 0;
    for (unsigned int q = 0; q < t.n_complex; ++q)
      largest_re = std::max(largest_re, std::abs(t.buffer[q][0])),
      largest_im = std::max(largest_im, std::abs(t.buffer[q][1]));
    imaginary = largest_im > largest_re;
    // The other part is rounding: the kernel's parity makes it vanish.
    Assert(std::min(largest_re, largest_im) <= 1e-10 * std::max(largest_re, largest_im),
           dealii::ExcMessage("a kernel block of [B] is neither even nor odd"));
    std::vector<double> spectrum(t.n_complex);
    for (unsigned int q = 0; q < t.n_complex; ++q)
      spectrum[q] = t.buffer[q][imaginary ? 1 : 0];
    return spectrum;
  }

  std::vector<double> InfluenceOperator::periodic_spectrum()
  {
    // u_z = c / r under a unit point force (Boussinesq), c the body's plus
    // an elastic stamp's; its 2D Fourier transform is 2 pi c / |q|. On a
    // period L the grid's frequencies are q = 2 pi (k1, k2) / L, k up to
    // M / 2 either way (FFTW's order: 0 ... n/2, then negative). The mean
    // mode of 1/|q| is infinite (the approach of an infinite periodic body
    // is not defined); it takes the compliance of the longest wavelength,
    // 2 pi c / (2 pi / L) = c L, so that a uniform pressure has a finite,
    // positive response and the depth a meaning (doc/theory.md section 12).
    double c = HalfSpaceKernels::point_load(2, 2, 1., 0., pair.body_shear_modulus, pair.body_poisson_ratio);
    if (pair.stamp_shear_modulus > 0)
      c += HalfSpaceKernels::point_load(2, 2, 1., 0., pair.stamp_shear_modulus, pair.stamp_poisson_ratio);
    const Transforms  &t = *transforms;
    const unsigned int n = t.n, columns = n / 2 + 1;
    const double       l = grid.side();
    zero_mode            = c * l;
    std::vector<double> spectrum(t.n_complex);
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < columns; ++i)
        {
          const double k2 = j <= n / 2 ? double(j) : double(j) - n;
          const double q  = 2 * M_PI / l * std::hypot(double(i), k2);
          spectrum[std::size_t(j) * columns + i] = q > 0 ? 2 * M_PI * c / q : zero_mode;
        }
    return spectrum;
  }

  void InfluenceOperator::setup_fft(const FftPlanning planning, const unsigned int threads)
  {
    fft                 = std::make_unique<FftData>();
    const unsigned nc   = n_components();
    setup_transforms(planning, threads);
    if (periodic)
      {
        fft->spectrum.push_back(periodic_spectrum());
        fft->imaginary.push_back(false);
        return;
      }
    // One component transforms its traction in the buffer: no array of its own.
    for (unsigned int c = 0; nc > 1 && c < nc; ++c)
      fft->traction_spectra.push_back(checked(fftw_alloc_complex(transforms->n_complex)));
    for (unsigned int a = 0; a < nc; ++a)
      for (unsigned int b = 0; b < nc; ++b)
        {
          bool imaginary = false;
          fft->spectrum.push_back(kernel_spectrum(a, b, imaginary));
          fft->imaginary.push_back(imaginary);
        }
  }

  void InfluenceOperator::apply_normal_inverse(Vector<double> &t, const Vector<double> &u) const
  {
    AssertDimension(u.size(), grid.n_cells());
    if (!transforms)
      setup_transforms(FftPlanning::estimate, 1);
    // The normal block's spectrum: the convolution's own when it has one
    // (block z-z), else the kernel's, made once. The kernel is even, so the
    // spectrum is real; it is positive (a positive, decreasing kernel), the
    // floor only guards rounding.
    if (!fft && normal_spectrum.empty())
      {
        const unsigned int z = n_components() - 1;
        bool               imaginary;
        normal_spectrum      = kernel_spectrum(z, z, imaginary);
      }
    const std::vector<double> &k = fft ? fft->spectrum[(n_components() - 1) * (n_components() + 1)] :
                                         normal_spectrum;
    if (normal_floor == 0)
      normal_floor = 1e-12 * *std::max_element(k.begin(), k.end());
    const Transforms &d = *transforms;
    transform_grid(u.begin(), d.buffer);
    for (unsigned int q = 0; q < d.n_complex; ++q)
      {
        const double r = 1. / std::max(k[q], normal_floor);
        d.buffer[q][0] *= r, d.buffer[q][1] *= r;
      }
    t.reinit(grid.n_cells());
    transform_back(t.begin(), 1. / (double(d.n) * d.n));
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
    const Transforms  &d = *transforms;
    const unsigned int nc = n_components(), cells = grid.n_cells();
    const auto traction_spectrum = [&](const unsigned int b) {
      return nc == 1 ? d.buffer : fft->traction_spectra[b];
    };
    for (unsigned int b = 0; b < nc; ++b)
      transform_grid(t.begin() + b * cells, traction_spectrum(b));

    for (unsigned int a = 0; a < nc; ++a)
      {
        fftw_complex *sum = d.buffer;
        for (unsigned int b = 0; b < nc; ++b)
          {
            const double       *k  = fft->spectrum[a * nc + b].data();
            const fftw_complex *s  = traction_spectrum(b); // may be sum itself: read first
            const bool          im = fft->imaginary[a * nc + b];
            for (unsigned int q = 0; q < d.n_complex; ++q)
              {
                // k s, or i k s for an imaginary spectrum
                const double re = im ? -k[q] * s[q][1] : k[q] * s[q][0];
                const double ii = im ? k[q] * s[q][0] : k[q] * s[q][1];
                if (b == 0)
                  sum[q][0] = re, sum[q][1] = ii;
                else
                  sum[q][0] += re, sum[q][1] += ii;
              }
          }
        transform_back(u.begin() + a * cells, 1. / (double(d.n) * d.n));
      }
  }

  std::size_t InfluenceOperator::memory_consumption() const
  {
    std::size_t bytes = dense.memory_consumption() + normal_spectrum.size() * sizeof(double);
    if (transforms)
      bytes += transforms->n_complex * sizeof(fftw_complex);
    if (fft)
      {
        bytes += fft->traction_spectra.size() * transforms->n_complex * sizeof(fftw_complex);
        for (const auto &s : fft->spectrum)
          bytes += s.size() * sizeof(double);
      }
    return bytes;
  }
} // namespace dualcontact
