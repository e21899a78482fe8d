#include <dualcontact/engine/fem/contact_surface.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_vector.h>

#include <algorithm>
#include <set>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    /** One node of S_c as it travels between ranks: sort key, position, normal, area. */
    struct Record
    {
      double key, x[3], n[3], area;
    };

    template <int dim>
    bool on_contact_face(const typename DoFHandler<dim>::active_cell_iterator &cell,
                         const unsigned int f)
    {
      return cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact;
    }

    /**
     * Which of a cell's dofs lie on its face @p f, from the face's own dof
     * list (exact for every element; a shape function's small round-off on
     * a face it does not touch must not make a node of it).
     */
    template <int dim>
    std::vector<bool> dofs_on_face(const typename DoFHandler<dim>::active_cell_iterator &cell,
                                   const unsigned int f, const std::vector<types::global_dof_index> &dofs)
    {
      std::vector<types::global_dof_index> face_dofs(cell->get_fe().n_dofs_per_face(f));
      cell->face(f)->get_dof_indices(face_dofs);
      std::vector<bool> on(dofs.size());
      for (unsigned i = 0; i < dofs.size(); ++i)
        on[i] = std::find(face_dofs.begin(), face_dofs.end(), dofs[i]) != face_dofs.end();
      return on;
    }

    /**
     * Area-weighted normals and lumped areas, summed over the faces of owned
     * cells into vectors of the displacement layout (normal component c at
     * the node's dof c; area at its first dof), then completed across ranks.
     *
     * On quadrilateral and hexahedral faces a node's area is the row sum of
     * the face mass, the integral of its shape function. A quadratic
     * triangle's vertex functions integrate to zero, so on simplices the
     * diagonal of the face mass is scaled to the face's area instead (HRZ
     * lumping; the same as the row sum for linear triangles): every node
     * keeps a positive area, and the areas still add up to the surface's.
     */
    template <int dim>
    std::pair<TrilinosWrappers::MPI::Vector, TrilinosWrappers::MPI::Vector>
    normal_and_area_sums(const FemDiscretization<dim> &space)
    {
      const auto                   &fe = space.fe;
      TrilinosWrappers::MPI::Vector normal_sum(space.owned, space.comm), area_sum(space.owned, space.comm);
      const Quadrature<dim - 1>     quadrature = space.face_quadrature(fe.degree + 1);
      FEFaceValues<dim> fv(*space.mapping, fe, quadrature,
                           update_values | update_normal_vectors | update_JxW_values);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<double>                  a(fe.n_dofs_per_cell()), n(fe.n_dofs_per_cell());
      for (const auto &cell : space.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned f : cell->face_indices())
            if (on_contact_face<dim>(cell, f))
              {
                fv.reinit(cell, f);
                cell->get_dof_indices(dofs);
                const std::vector<bool> on_face = dofs_on_face<dim>(cell, f, dofs);
                double face_area = 0, diagonal_sum = 0;
                for (unsigned q = 0; q < quadrature.size(); ++q)
                  face_area += fv.JxW(q);
                for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                  {
                    a[i] = n[i] = 0;
                    if (!on_face[i])
                      continue;
                    const unsigned c = fe.system_to_component_index(i).first;
                    for (unsigned q = 0; q < quadrature.size(); ++q)
                      {
                        const double phi    = fv.shape_value_component(i, q, c);
                        const double weight = (space.simplex ? phi * phi : phi) * fv.JxW(q);
                        a[i] += weight;
                        n[i] += weight * fv.normal_vector(q)[c];
                      }
                    if (c == 0)
                      diagonal_sum += a[i];
                  }
                const double scale = space.simplex ? face_area / diagonal_sum : 1.;
                for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                  {
                    if (a[i] == 0 && n[i] == 0)
                      continue;
                    normal_sum[dofs[i]] += scale * n[i];
                    if (fe.system_to_component_index(i).first == 0)
                      area_sum[dofs[i]] += scale * a[i];
                  }
              }
      normal_sum.compress(VectorOperation::add);
      area_sum.compress(VectorOperation::add);
      return {std::move(normal_sum), std::move(area_sum)};
    }

    /** The node whose first-component dof is local dof @p i, among a cell's @p dofs. */
    template <int dim>
    typename ContactSurface<dim>::Node node_at(const FESystem<dim> &fe, const unsigned int i,
                                               const std::vector<types::global_dof_index> &dofs)
    {
      typename ContactSurface<dim>::Node node;
      const unsigned int                 base = fe.system_to_component_index(i).second;
      for (unsigned j = 0; j < fe.n_dofs_per_cell(); ++j)
        if (fe.system_to_component_index(j).second == base)
          node.dofs[fe.system_to_component_index(j).first] = dofs[j];
      return node;
    }

  } // namespace

  template <int dim>
  ContactSurface<dim>::ContactSurface(const FemDiscretization<dim>     &space,
                                      const AffineConstraints<double> &held)
    : comm(space.comm)
  {
    const auto &fe                   = space.fe;
    const auto [normal_sum, area_sum] = normal_and_area_sums(space);

    // The owned nodes of S_c, with every component's dof.
    std::vector<Record>                     mine;
    std::map<types::global_dof_index, Node> owned_nodes;
    std::vector<types::global_dof_index>    dofs(fe.n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (on_contact_face<dim>(cell, f))
            {
              cell->get_dof_indices(dofs);
              const std::vector<bool> on_face = dofs_on_face<dim>(cell, f, dofs);
              for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                {
                  if (fe.system_to_component_index(i).first != 0 || !on_face[i] ||
                      !space.owned.is_element(dofs[i]) || owned_nodes.count(dofs[i]))
                    continue;
                  Node           node = node_at(fe, i, dofs);
                  Tensor<1, dim> n;
                  for (unsigned d = 0; d < dim; ++d)
                    n[d] = normal_sum[node.dofs[d]];
                  if (n.norm() == 0)
                    continue;
                  n /= n.norm();
                  const Point<3> n3 = to_3d<dim>(n);
                  node.component    = dominant_component<dim>(n3);
                  if (held.is_constrained(node.dofs[node.component]))
                    continue;
                  owned_nodes[dofs[i]] = node;
                  const Point<3> x3    = to_3d<dim>(
                    space.mapping->transform_unit_to_real_cell(cell, fe.get_unit_support_points()[i]));
                  mine.push_back({double(dofs[i]), {x3[0], x3[1], x3[2]}, {n3[0], n3[1], n3[2]},
                                  area_sum[dofs[i]]});
                }
            }

    // One global list, the same on every rank, sorted by key.
    std::vector<double> flat;
    for (const auto &r : mine)
      flat.insert(flat.end(), {r.key, r.x[0], r.x[1], r.x[2], r.n[0], r.n[1], r.n[2], r.area});
    std::vector<Record> records;
    for (const auto &part : Utilities::MPI::all_gather(comm, flat))
      for (std::size_t i = 0; i + 8 <= part.size(); i += 8)
        records.push_back({part[i], {part[i + 1], part[i + 2], part[i + 3]},
                           {part[i + 4], part[i + 5], part[i + 6]}, part[i + 7]});
    std::sort(records.begin(), records.end(),
              [](const Record &a, const Record &b) { return a.key < b.key; });

    area_list.reinit(records.size());
    std::map<types::global_dof_index, unsigned int> index_of;
    for (unsigned k = 0; k < records.size(); ++k)
      {
        point_list.emplace_back(records[k].x[0], records[k].x[1], records[k].x[2]);
        normal_list.push_back(Point<3>(records[k].n[0], records[k].n[1], records[k].n[2]));
        area_list[k] = records[k].area;
        index_of[types::global_dof_index(records[k].key)] = k;
      }
    for (const auto &[key, node] : owned_nodes)
      {
        nodes[index_of.at(key)] = node;
        owned.push_back(index_of.at(key));
      }
    add_ghost_nodes(space, index_of);
    find_neighbours_and_rim(space, index_of);
  }

  template <int dim>
  void ContactSurface<dim>::find_neighbours_and_rim(
    const FemDiscretization<dim> &space, const std::map<types::global_dof_index, unsigned int> &index_of)
  {
    // The keys (first-component dofs) on free or fixed faces of every cell
    // this rank sees; ghost cells cover all cells around an owned node.
    const auto                          &fe = space.fe;
    std::set<types::global_dof_index>    outer;
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && (cell->face(f)->boundary_id() == BoundaryId::free ||
                                               cell->face(f)->boundary_id() == BoundaryId::fixed ||
                                               cell->face(f)->boundary_id() == BoundaryId::side_in_plane))
            {
              cell->get_dof_indices(dofs);
              const std::vector<bool> on_face = dofs_on_face<dim>(cell, f, dofs);
              for (unsigned i = 0; i < dofs.size(); ++i)
                if (on_face[i] && fe.system_to_component_index(i).first == 0)
                  outer.insert(dofs[i]);
            }
    // Each owned S_c face as its count of keys, then the keys; and the
    // keys of S_c that are outer too.
    std::vector<double> faces, outer_on_surface;
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (on_contact_face<dim>(cell, f))
            {
              cell->get_dof_indices(dofs);
              const std::vector<bool> on_face = dofs_on_face<dim>(cell, f, dofs);
              std::vector<double>     keys;
              for (unsigned i = 0; i < dofs.size(); ++i)
                if (on_face[i] && fe.system_to_component_index(i).first == 0)
                  {
                    keys.push_back(double(dofs[i]));
                    if (outer.count(dofs[i]))
                      outer_on_surface.push_back(double(dofs[i]));
                  }
              faces.push_back(double(keys.size()));
              faces.insert(faces.end(), keys.begin(), keys.end());
            }
    std::set<types::global_dof_index> rim_keys;
    for (const auto &part : Utilities::MPI::all_gather(comm, outer_on_surface))
      for (const double key : part)
        rim_keys.insert(types::global_dof_index(key));

    std::vector<std::set<unsigned int>> near(size());
    rim.assign(size(), false);
    for (const auto &part : Utilities::MPI::all_gather(comm, faces))
      for (std::size_t i = 0; i < part.size(); i += 1 + std::size_t(part[i]))
        for (std::size_t a = i + 1; a <= i + std::size_t(part[i]); ++a)
          {
            const auto ka = index_of.find(types::global_dof_index(part[a]));
            if (ka == index_of.end())
              continue;
            rim[ka->second] = rim[ka->second] || rim_keys.count(ka->first);
            for (std::size_t b = i + 1; b <= i + std::size_t(part[i]); ++b)
              {
                const auto key_b = types::global_dof_index(part[b]);
                const auto kb    = index_of.find(key_b);
                if (kb != index_of.end() && kb->second != ka->second)
                  near[ka->second].insert(kb->second);
                else if (kb == index_of.end() && rim_keys.count(key_b))
                  rim[ka->second] = true; // beside a node held on the outer boundary
              }
          }
    neighbours.assign(size(), {});
    for (unsigned k = 0; k < size(); ++k)
      neighbours[k].assign(near[k].begin(), near[k].end());
  }

  template <int dim>
  void ContactSurface<dim>::add_ghost_nodes(
    const FemDiscretization<dim> &space, const std::map<types::global_dof_index, unsigned int> &index_of)
  {
    const auto                          &fe = space.fe;
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : space.dof_handler.active_cell_iterators())
      if (cell->is_ghost())
        {
          cell->get_dof_indices(dofs);
          for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              const auto it = index_of.find(dofs[i]);
              if (fe.system_to_component_index(i).first != 0 || it == index_of.end() ||
                  nodes.count(it->second))
                continue;
              Node node           = node_at(fe, i, dofs);
              node.component      = dominant_component<dim>(normal_list[it->second]);
              nodes[it->second]   = node;
            }
        }
  }

  template <int dim>
  void ContactSurface<dim>::restrict_to(const std::vector<unsigned int> &keep,
                                        const std::vector<bool>         &beyond_stamp)
  {
    std::map<unsigned int, unsigned int> new_index;
    for (unsigned k = 0; k < keep.size(); ++k)
      new_index[keep[k]] = k;
    std::vector<Point<3>>     p;
    std::vector<Tensor<1, 3>> n;
    Vector<double>            a(keep.size());
    for (unsigned k = 0; k < keep.size(); ++k)
      {
        p.push_back(point_list[keep[k]]);
        n.push_back(normal_list[keep[k]]);
        a[k] = area_list[keep[k]];
      }
    std::map<unsigned int, Node> kept_nodes;
    for (const auto &[k, node] : nodes)
      if (new_index.count(k))
        kept_nodes[new_index[k]] = node;
    std::vector<unsigned int> kept_owned;
    for (const unsigned k : owned)
      if (new_index.count(k))
        kept_owned.push_back(new_index[k]);
    // A kept node beside one left out is on the new rim, unless the stamp ends before that one.
    std::vector<std::vector<unsigned int>> kept_neighbours(keep.size());
    std::vector<bool>                      kept_rim(keep.size());
    for (unsigned k = 0; k < keep.size(); ++k)
      {
        kept_rim[k] = rim[keep[k]];
        for (const unsigned j : neighbours[keep[k]])
          if (new_index.count(j))
            kept_neighbours[k].push_back(new_index[j]);
          else if (!beyond_stamp[j])
            kept_rim[k] = true;
      }
    point_list = p, normal_list = n, area_list = a;
    nodes = kept_nodes, owned = kept_owned;
    neighbours = kept_neighbours, rim = kept_rim;
  }

  template <int dim>
  Vector<double> ContactSurface<dim>::gather(const Vector<double> &values) const
  {
    Vector<double> all(values.size());
    Utilities::MPI::sum(values, comm, all);
    return all;
  }

  template class ContactSurface<2>;
  template class ContactSurface<3>;
} // namespace dualcontact
