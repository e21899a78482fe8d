#pragma once

/**
 * @file
 * @brief The friction and rolling fields of a state, as both engines write
 * them to their field files under the same names: the tangential traction
 * in the contact frame (traction_t1, traction_t2) and the status (0
 * separated, 1 stick, 2 slip) with friction; the slip per unit rolling
 * distance, v_T' / |v_c| (slip_t1, slip_t2), when rolling; and the same
 * as vectors in x1, x2, x3 where an engine writes vectors.
 */

#include <dualcontact/contact/constraint.h>
#include <dualcontact/contact/surface_state.h>

#include <array>
#include <list>
#include <string>
#include <utility>
#include <vector>

namespace dualcontact
{
  class FrictionFields
  {
  public:
    explicit FrictionFields(const SurfaceState &state)
    {
      if (state.traction.n_components() == 3)
        {
          add("traction_t1", state.traction.component(1));
          add("traction_t2", state.traction.component(2));
          add("status", state.sets.status_indicator());
        }
      if (state.rolling_slip.n_points() == state.traction.n_points() &&
          state.rolling_slip.n_components() == 3)
        {
          add("slip_t1", state.rolling_slip.component(1));
          add("slip_t2", state.rolling_slip.component(2));
        }
    }

    /**
     * @brief A field of the contact frame (components @p first to 2 of
     * @p field at each point, frame of @p directions) as x1, x2, x3
     * components: the traction the stamp exerts on the body (first = 0),
     * the slip (first = 1), as vectors for ParaView's glyphs. A field of the
     * normal component only gives that component along the direction.
     */
    static std::array<Vector<double>, 3> in_global_frame(const SurfaceField                  &field,
                                                         const std::vector<dealii::Tensor<1, 3>> &directions,
                                                         const unsigned int                      first)
    {
      std::array<Vector<double>, 3> xyz;
      for (auto &v : xyz)
        v.reinit(field.n_points());
      for (unsigned int k = 0; k < field.n_points(); ++k)
        {
          const auto frame = contact_frame(directions[k]);
          for (unsigned int j = first; j < field.n_components(); ++j)
            for (unsigned int d = 0; d < 3; ++d)
              xyz[d][k] += field(k, j) * frame[j][d];
        }
      return xyz;
    }

    /** @brief Append (name, values) to @p fields; the values live as long as this object. */
    void append_to(std::vector<std::pair<std::string, const Vector<double> *>> &fields) const
    {
      for (const auto &[name, values] : named)
        fields.emplace_back(name, &values);
    }

  private:
    std::list<std::pair<std::string, Vector<double>>> named; ///< a list: appending keeps addresses

    void add(const std::string &name, Vector<double> values) { named.emplace_back(name, std::move(values)); }
  };
} // namespace dualcontact
