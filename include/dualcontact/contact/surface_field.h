#pragma once

/**
 * @file
 * @brief A field on the contact points: n_points x n_components values in
 * component blocks (entry c * n_points + k is component c at point k).
 *
 * Components are in each point's contact frame (doc/conventions.md):
 * component 0 along the constraint direction c (the normal one), 1 and 2
 * along the two tangents. A frictionless scene carries the normal component
 * alone; a law with friction asks for all three.
 */

#include <deal.II/lac/vector.h>

namespace dualcontact
{
  using dealii::Vector;

  class SurfaceField
  {
  public:
    SurfaceField() = default;
    SurfaceField(const unsigned int n_points, const unsigned int n_components)
    {
      reinit(n_points, n_components);
    }

    /** @brief Resize to @p n_points x @p n_components, all zero. */
    void reinit(const unsigned int n_points, const unsigned int n_components)
    {
      points     = n_points;
      components = n_components;
      data.reinit(n_points * n_components);
    }

    unsigned int n_points() const { return points; }
    unsigned int n_components() const { return components; }

    double &operator()(const unsigned int point, const unsigned int component)
    {
      return data[component * points + point];
    }
    double operator()(const unsigned int point, const unsigned int component) const
    {
      return data[component * points + point];
    }

    /** @brief Component @p c at every point, as its own vector. */
    Vector<double> component(const unsigned int c) const
    {
      Vector<double> v(points);
      for (unsigned int k = 0; k < points; ++k)
        v[k] = (*this)(k, c);
      return v;
    }

    /** @brief All values, in component blocks: what the schemes step on. */
    Vector<double>       &values() { return data; }
    const Vector<double> &values() const { return data; }

  private:
    unsigned int   points     = 0;
    unsigned int   components = 0;
    Vector<double> data;
  };
} // namespace dualcontact
