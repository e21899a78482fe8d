#include <dualcontact/engine/fem/elasticity.h>

namespace dualcontact
{
  using namespace dealii;

  template <int dim>
  void elastic_cell_matrix(const FEValues<dim> &fv, const double G, const double nu,
                           const bool mean_dilatation, FullMatrix<double> &k)
  {
    const unsigned int               n      = fv.dofs_per_cell;
    const double                     lambda = lame_lambda(G, nu);
    const FEValuesExtractors::Vector u(0);
    std::vector<SymmetricTensor<2, dim>> eps(n);
    std::vector<double>                  div(n), mean_div(n, 0.);
    double                               volume = 0;
    k.reinit(n, n);
    for (unsigned int q = 0; q < fv.n_quadrature_points; ++q)
      {
        for (unsigned int i = 0; i < n; ++i)
          {
            eps[i] = fv[u].symmetric_gradient(i, q);
            div[i] = trace(eps[i]);
            mean_div[i] += div[i] * fv.JxW(q);
          }
        volume += fv.JxW(q);
        const double volumetric = mean_dilatation ? 0. : lambda;
        // The upper triangle only, mirrored below: half the work, and K
        // symmetric to the last bit (CG and the AMG assume it is).
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = i; j < n; ++j)
            k(i, j) += (volumetric * div[i] * div[j] + 2 * G * (eps[i] * eps[j])) * fv.JxW(q);
      }
    if (mean_dilatation)
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = i; j < n; ++j)
          k(i, j) += lambda * mean_div[i] * mean_div[j] / volume;
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < i; ++j)
        k(i, j) = k(j, i);
  }

  template <int dim>
  CellStiffness<dim>::CellStiffness(const Mapping<dim> &mapping, const FiniteElement<dim> &fe,
                                    const Quadrature<dim> &quadrature, const double G,
                                    const double nu, const bool mean_dilatation)
    : fe_values(mapping, fe, quadrature, update_gradients | update_JxW_values)
    , shear_modulus(G)
    , poisson_ratio(nu)
    , mean_dilatation(mean_dilatation)
  {}

  template <int dim>
  const FullMatrix<double> &CellStiffness<dim>::of(const typename Triangulation<dim>::cell_iterator &cell)
  {
    fe_values.reinit(cell);
    if (!has_matrix || fe_values.get_cell_similarity() != CellSimilarity::translation)
      {
        elastic_cell_matrix(fe_values, shear_modulus, poisson_ratio, mean_dilatation, k);
        has_matrix = true;
        ++computed;
      }
    return k;
  }

  template <int dim>
  SymmetricTensor<2, dim> stress(const Tensor<2, dim> &grad_u, const double G, const double nu)
  {
    const SymmetricTensor<2, dim> eps = symmetrize(grad_u);
    return 2 * G * eps + lame_lambda(G, nu) * trace(eps) * unit_symmetric_tensor<dim>();
  }

  template void elastic_cell_matrix<2>(const FEValues<2> &, double, double, bool, FullMatrix<double> &);
  template void elastic_cell_matrix<3>(const FEValues<3> &, double, double, bool, FullMatrix<double> &);
  template class CellStiffness<2>;
  template class CellStiffness<3>;
  template SymmetricTensor<2, 2> stress<2>(const Tensor<2, 2> &, double, double);
  template SymmetricTensor<2, 3> stress<3>(const Tensor<2, 3> &, double, double);
} // namespace dualcontact
