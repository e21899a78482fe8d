#include <dualcontact/elasticity.h>
#include <dualcontact/fem_body.h>
#include <dualcontact/input_error.h>
#include <dualcontact/output_files.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <chrono>
#include <iomanip>
#include <sstream>

namespace dualcontact
{
  using namespace dealii;

  namespace
  {
    double seconds_since(const std::chrono::steady_clock::time_point &t)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }

    /** dim-dimensional point or vector as 3D: in 2D the second axis is x3. */
    template <int dim, typename T>
    Point<3> to_3d(const T &x)
    {
      return dim == 3 ? Point<3>(x[0], x[1], x[2]) : Point<3>(x[0], 0., x[dim - 1]);
    }
    template <int dim>
    double component_3d(const Tensor<1, 3> &v, const unsigned int c)
    {
      return dim == 3 ? v[c] : v[c == 0 ? 0 : 2];
    }
  } // namespace

  template <int dim>
  struct FemBody<dim>::LinearSystem
  {
    AffineConstraints<double>                   constraints;
    TrilinosWrappers::SparseMatrix              matrix;
    TrilinosWrappers::PreconditionAMG           amg;
    std::unique_ptr<TrilinosWrappers::SolverDirect> direct;
    std::unique_ptr<Epetra_MultiVector>         null_space;
    TrilinosWrappers::MPI::Vector               solution; ///< owned, the warm start
    TrilinosWrappers::MPI::Vector               residual; ///< owned, scratch for the warm-start test
  };

  template <int dim>
  FemBody<dim>::FemBody(const SceneParameters &scene, const std::string &scene_file,
                        MPI_Comm communicator, const EntryLocator &locate)
    : comm(communicator)
    , scene(scene)
    , tria(make_body_mesh<dim>(scene.body, scene_file, communicator, locate))
    , fe(FE_Q<dim>(scene.body.fe.degree), dim)
    , mapping(scene.body.model == "hemisphere" ? scene.body.fe.degree + 1 : 1)
    , dof_handler(*tria)
  {
    const auto start = std::chrono::steady_clock::now();
    dof_handler.distribute_dofs(fe);
    owned = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    make_constraints(base_constraints, nullptr, false);
    hanging_constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, hanging_constraints);
    hanging_constraints.close();
    setup_contact_nodes();
    if (points.empty())
      throw InputError(locate("Body/Model") + ": entry 'Body/Model': the body has no "
                       "free node on its contact boundary (boundary id " +
                       std::to_string(BoundaryId::contact) + " after import)");
    directions = normals;
    setup_surface_cells();

    // Rigid-body modes at the owned dofs, the null space for the AMG.
    std::map<types::global_dof_index, Point<dim>> support;
    DoFTools::map_dofs_to_support_points(mapping, dof_handler, support);
    const unsigned int n_modes = dim == 3 ? 6 : 3;
    rigid_body_modes.assign(n_modes, std::vector<double>(owned.n_elements()));
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (owned.is_element(dofs[i]))
              {
                const unsigned c = fe.system_to_component_index(i).first;
                const unsigned l = owned.index_within_set(dofs[i]);
                const Point<dim> &x = support[dofs[i]];
                rigid_body_modes[c][l] = 1.;
                if (dim == 2)
                  rigid_body_modes[2][l] = (c == 0 ? -x[1] : x[0]);
                else
                  {
                    // rotations about x3, x1, x2
                    const double r[3][3] = {{-x[1], x[0], 0}, {0, -x[2], x[1]}, {x[2], 0, -x[0]}};
                    for (unsigned m = 0; m < 3; ++m)
                      rigid_body_modes[3 + m][l] = r[m][c];
                  }
              }
        }
    stats.setup_seconds += seconds_since(start);
  }

  template <int dim>
  FemBody<dim>::~FemBody() = default;

  template <int dim>
  void FemBody<dim>::make_constraints(AffineConstraints<double> &c, const Vector<double> *w,
                                      const bool with_contact) const
  {
    // Built whole every time rather than merged: close() must resolve the
    // chains hanging node -> contact node with the current inhomogeneities.
    c.clear();
    c.reinit(relevant);
    if (with_contact)
      add_contact_lines(c, w);
    DoFTools::make_hanging_node_constraints(dof_handler, c);
    VectorTools::interpolate_boundary_values(mapping, dof_handler, BoundaryId::fixed,
                                             Functions::ZeroFunction<dim>(dim), c);
    for (const unsigned id : {BoundaryId::symmetry_x, BoundaryId::symmetry_y})
      {
        ComponentMask mask(dim, false);
        mask.set(id == BoundaryId::symmetry_x ? 0 : 1, true);
        VectorTools::interpolate_boundary_values(mapping, dof_handler, id,
                                                 Functions::ZeroFunction<dim>(dim), c, mask);
      }
    c.close();
  }

  template <int dim>
  void FemBody<dim>::setup_contact_nodes()
  {
    // Area-weighted normals and lumped areas, summed over the faces of owned
    // cells into vectors of the displacement layout (normal component c at
    // the node's dof c; area at its first dof), then completed across ranks.
    TrilinosWrappers::MPI::Vector normal_sum(owned, comm), area_sum(owned, comm);
    const QGauss<dim - 1>         quadrature(fe.degree + 1);
    FEFaceValues<dim>             fv(mapping, fe, quadrature,
                         update_values | update_normal_vectors | update_JxW_values);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact)
            {
              fv.reinit(cell, f);
              cell->get_dof_indices(dofs);
              for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                {
                  const unsigned c = fe.system_to_component_index(i).first;
                  double         a = 0, n = 0;
                  for (unsigned q = 0; q < quadrature.size(); ++q)
                    {
                      const double phi = fv.shape_value_component(i, q, c) * fv.JxW(q);
                      a += phi;
                      n += phi * fv.normal_vector(q)[c];
                    }
                  if (a == 0 && n == 0)
                    continue;
                  normal_sum[dofs[i]] += n;
                  if (c == 0)
                    area_sum[dofs[i]] += a;
                }
            }
    normal_sum.compress(VectorOperation::add);
    area_sum.compress(VectorOperation::add);

    // The owned nodes of S_c: every component's dof, and which component
    // the constraint will solve for (the largest of the normal).
    struct Record
    {
      double key, x[3], n[3], area;
    };
    std::vector<Record> mine;
    std::map<types::global_dof_index, Node> owned_nodes;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact)
            {
              cell->get_dof_indices(dofs);
              for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
                {
                  const auto [c, base] = fe.system_to_component_index(i);
                  if (c != 0 || !fe.has_support_on_face(i, f) || !owned.is_element(dofs[i]))
                    continue;
                  if (owned_nodes.count(dofs[i]))
                    continue;
                  Node node;
                  for (unsigned j = 0; j < fe.n_dofs_per_cell(); ++j)
                    if (fe.system_to_component_index(j).second == base)
                      node.dofs[fe.system_to_component_index(j).first] = dofs[j];
                  Tensor<1, dim> n;
                  for (unsigned d = 0; d < dim; ++d)
                    n[d] = normal_sum[node.dofs[d]];
                  if (n.norm() == 0)
                    continue;
                  n /= n.norm();
                  node.component = 0;
                  for (unsigned d = 1; d < dim; ++d)
                    if (std::abs(n[d]) > std::abs(n[node.component]))
                      node.component = d;
                  // Nodes held by other constraints (fixed, hanging) are not free.
                  if (base_constraints.is_constrained(node.dofs[node.component]))
                    continue;
                  owned_nodes[dofs[i]] = node;
                  const Point<dim> x = cell->face(f)->at_boundary() ?
                                         mapping.transform_unit_to_real_cell(
                                           cell, fe.get_unit_support_points()[i]) :
                                         Point<dim>();
                  Record r{double(dofs[i]), {}, {}, area_sum[dofs[i]]};
                  const Point<3> x3 = to_3d<dim>(x), n3 = to_3d<dim>(n);
                  for (unsigned d = 0; d < 3; ++d)
                    r.x[d] = x3[d], r.n[d] = n3[d];
                  mine.push_back(r);
                }
            }

    // One global list, the same on every rank, sorted by key.
    std::vector<double> flat;
    for (const auto &r : mine)
      flat.insert(flat.end(), {r.key, r.x[0], r.x[1], r.x[2], r.n[0], r.n[1], r.n[2], r.area});
    const auto all = Utilities::MPI::all_gather(comm, flat);
    std::vector<Record> records;
    for (const auto &part : all)
      for (std::size_t i = 0; i + 7 < part.size() + 0 && i < part.size(); i += 8)
        records.push_back({part[i], {part[i + 1], part[i + 2], part[i + 3]},
                           {part[i + 4], part[i + 5], part[i + 6]}, part[i + 7]});
    std::sort(records.begin(), records.end(),
              [](const Record &a, const Record &b) { return a.key < b.key; });

    points.clear(), normals.clear();
    areas.reinit(records.size());
    std::map<types::global_dof_index, unsigned int> index_of;
    for (unsigned k = 0; k < records.size(); ++k)
      {
        points.emplace_back(records[k].x[0], records[k].x[1], records[k].x[2]);
        Tensor<1, 3> n;
        for (unsigned d = 0; d < 3; ++d)
          n[d] = records[k].n[d];
        normals.push_back(n);
        areas[k] = records[k].area;
        index_of[types::global_dof_index(records[k].key)] = k;
      }

    // Locally relevant nodes: owned ones, and ghosts found on ghost cells.
    relevant_nodes.clear();
    owned_points.clear();
    for (const auto &[key, node] : owned_nodes)
      {
        relevant_nodes[index_of.at(key)] = node;
        owned_points.push_back(index_of.at(key));
      }
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_ghost())
        {
          cell->get_dof_indices(dofs);
          for (unsigned i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              const auto [c, base] = fe.system_to_component_index(i);
              const auto it        = index_of.find(dofs[i]);
              if (c != 0 || it == index_of.end() || relevant_nodes.count(it->second))
                continue;
              Node node;
              for (unsigned j = 0; j < fe.n_dofs_per_cell(); ++j)
                if (fe.system_to_component_index(j).second == base)
                  node.dofs[fe.system_to_component_index(j).first] = dofs[j];
              const Tensor<1, 3> &n = normals[it->second];
              node.component        = 0;
              for (unsigned d = 1; d < dim; ++d)
                if (std::abs(component_3d<dim>(n, d)) > std::abs(component_3d<dim>(n, node.component)))
                  node.component = d;
              relevant_nodes[it->second] = node;
            }
        }
  }

  template <int dim>
  void FemBody<dim>::restrict_contact_points(const std::vector<unsigned int> &keep)
  {
    std::map<unsigned int, unsigned int> new_index;
    for (unsigned k = 0; k < keep.size(); ++k)
      new_index[keep[k]] = k;
    std::vector<Point<3>>     p;
    std::vector<Tensor<1, 3>> n, c;
    Vector<double>            a(keep.size());
    for (unsigned k = 0; k < keep.size(); ++k)
      {
        p.push_back(points[keep[k]]);
        n.push_back(normals[keep[k]]);
        c.push_back(directions[keep[k]]);
        a[k] = areas[keep[k]];
      }
    std::map<unsigned int, Node> nodes;
    for (const auto &[k, node] : relevant_nodes)
      if (new_index.count(k))
        nodes[new_index[k]] = node;
    std::vector<unsigned int> mine;
    for (const unsigned k : owned_points)
      if (new_index.count(k))
        mine.push_back(new_index[k]);
    points = p, normals = n, directions = c, areas = a;
    relevant_nodes = nodes, owned_points = mine;
    dual.reset(), primal.reset();
  }

  template <int dim>
  void FemBody<dim>::set_directions(const std::vector<Tensor<1, 3>> &d)
  {
    AssertDimension(d.size(), points.size());
    double change = 0;
    for (unsigned k = 0; k < d.size(); ++k)
      change = std::max(change, (d[k] - directions[k]).norm());
    directions = d;
    // The dual system's matrix carries the directions in its constraints.
    if (change > 0)
      dual.reset();
  }

  template <int dim>
  void FemBody<dim>::setup_surface_cells()
  {
    // Every dof on a contact face, and every dof whose constraint inherits a
    // contact value: hanging nodes on S_c, and hanging nodes below it whose
    // masters lie on S_c (the centre of a refined face normal to S_c).
    std::set<types::global_dof_index> surface_dofs;
    {
      AffineConstraints<double> probe;
      Vector<double>            ones(points.size());
      ones = 1.;
      make_constraints(probe, &ones, true);
      for (const auto i : relevant)
        if (probe.is_inhomogeneously_constrained(i))
          surface_dofs.insert(i);
    }
    std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == BoundaryId::contact)
            {
              cell->face(f)->get_dof_indices(face_dofs);
              surface_dofs.insert(face_dofs.begin(), face_dofs.end());
            }
    const QGauss<dim> quadrature(fe.degree + 1);
    FEValues<dim>     fv(mapping, fe, quadrature, update_gradients | update_JxW_values);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    surface_cells.clear();
    surface_cell_matrices.clear();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          if (std::none_of(dofs.begin(), dofs.end(),
                           [&](auto d) { return surface_dofs.count(d) > 0; }))
            continue;
          fv.reinit(cell);
          FullMatrix<double> k;
          elastic_cell_matrix(fv, scene.material.shear_modulus, scene.material.poisson_ratio, k);
          surface_cells.push_back(cell);
          surface_cell_matrices.push_back(k);
        }
  }

  template <int dim>
  void FemBody<dim>::add_contact_lines(AffineConstraints<double> &c, const Vector<double> *w) const
  {
    // c_k . u = w_k, solved for the node's chosen component:
    // u_m = sum_{j != m} (-c_j / c_m) u_j + w_k / c_m.
    for (const auto &[k, node] : relevant_nodes)
      {
        const unsigned m  = node.component;
        const double   cm = component_3d<dim>(directions[k], m);
        if (std::abs(cm) < 0.2)
          throw std::runtime_error("contact direction nearly tangential to the body at a node");
        c.add_line(node.dofs[m]);
        for (unsigned j = 0; j < dim; ++j)
          if (j != m)
            c.add_entry(node.dofs[m], node.dofs[j], -component_3d<dim>(directions[k], j) / cm);
        c.set_inhomogeneity(node.dofs[m], w ? (*w)[k] / cm : 0.);
      }
  }

  template <int dim>
  std::unique_ptr<typename FemBody<dim>::LinearSystem>
  FemBody<dim>::make_system(const AffineConstraints<double> &constraints)
  {
    const auto start  = std::chrono::steady_clock::now();
    auto       system = std::make_unique<LinearSystem>();
    system->constraints.copy_from(constraints);

    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dof_handler, dsp, system->constraints, false);
    SparsityTools::distribute_sparsity_pattern(dsp, owned, comm, relevant);
    system->matrix.reinit(owned, owned, dsp, comm);

    const QGauss<dim> quadrature(fe.degree + 1);
    FEValues<dim>     fv(mapping, fe, quadrature, update_gradients | update_JxW_values);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    FullMatrix<double>                   k;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fv.reinit(cell);
          elastic_cell_matrix(fv, scene.material.shear_modulus, scene.material.poisson_ratio, k);
          cell->get_dof_indices(dofs);
          system->constraints.distribute_local_to_global(k, dofs, system->matrix);
        }
    system->matrix.compress(VectorOperation::add);

    if (scene.body.fe.linear_solver == "direct")
      {
        static SolverControl control;
        system->direct = std::make_unique<TrilinosWrappers::SolverDirect>(
          control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
        system->direct->initialize(system->matrix);
      }
    else
      {
        TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = fe.degree > 1;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        Teuchos::ParameterList              list;
        std::unique_ptr<Epetra_MultiVector> unused;
        data.set_parameters(list, unused, system->matrix);
        // deal.II 9.4 passes only constant modes; elasticity wants the
        // rotations too, so the null space is handed to ML directly.
        const unsigned n_modes = rigid_body_modes.size();
        system->null_space = std::make_unique<Epetra_MultiVector>(
          system->matrix.trilinos_matrix().RowMap(), n_modes);
        for (unsigned m = 0; m < n_modes; ++m)
          for (unsigned l = 0; l < owned.n_elements(); ++l)
            (*system->null_space)[m][l] = rigid_body_modes[m][l];
        list.set("null space: type", "pre-computed");
        list.set("null space: dimension", int(n_modes));
        list.set("null space: vectors", system->null_space->Values());
        system->amg.initialize(system->matrix, list);
      }
    system->solution.reinit(owned, comm);
    system->residual.reinit(owned, comm);
    stats.assembly_seconds += seconds_since(start);
    return system;
  }

  template <int dim>
  void FemBody<dim>::solve(LinearSystem &system, const TrilinosWrappers::MPI::Vector &rhs)
  {
    const auto start = std::chrono::steady_clock::now();
    const auto &fe_parameters = scene.body.fe;
    SolverControl control(fe_parameters.max_linear_iterations,
                          std::max(fe_parameters.linear_tolerance * rhs.l2_norm(), 1e-300));
    try
      {
        if (rhs.l2_norm() == 0)
          system.solution = 0;
        else if (system.direct)
          system.direct->solve(system.solution, rhs);
        else
          {
            // Warm start from the last solution, unless it is a worse guess
            // than zero (after the step estimate, or when the load drops by
            // orders of magnitude): the tolerance is relative to the
            // right-hand side, and a start far above it asks CG for more
            // digits than double precision holds.
            if (system.matrix.residual(system.residual, system.solution, rhs) >= rhs.l2_norm())
              system.solution = 0;
            TrilinosWrappers::SolverCG cg(control);
            cg.solve(system.matrix, system.solution, rhs, system.amg);
          }
      }
    catch (const SolverControl::NoConvergence &e)
      {
        std::ostringstream message;
        message << std::setprecision(3) << "the elastic solve (CG with AMG) did not converge in "
                << e.last_step << " iterations: residual " << e.last_residual << " against "
                << control.tolerance()
                << " (raise Body/Finite element/Maximum linear iterations, or use "
                   "Linear solver = direct)";
        throw LinearSolverFailure(message.str());
      }
    catch (const ExceptionBase &e)
      {
        // Trilinos reports its own failures (AztecOO's loss of precision,
        // Amesos's singular matrix) as deal.II exceptions: the same stop.
        std::string text = e.what();
        const auto  info = text.find("Additional information:");
        if (info != std::string::npos)
          text = text.substr(info + std::string("Additional information:").size());
        std::istringstream words(text);
        std::string        word, brief;
        while (words >> word && word.rfind("----", 0) != 0 && word != "Stacktrace:")
          brief += (brief.empty() ? "" : " ") + word;
        throw LinearSolverFailure("the elastic solve failed in Trilinos: " + brief +
                                  " (a loss of precision means Body/Finite element/"
                                  "Linear solver tolerance asks for more than double "
                                  "precision holds)");
      }
    system.constraints.distribute(system.solution);
    last_solution.reinit(owned, relevant, comm);
    last_solution = system.solution;
    const double s = seconds_since(start);
    if (stats.n_solves == 0)
      stats.first_solve_seconds = s;
    stats.solve_seconds += s;
    stats.linear_iterations += control.last_step();
    ++stats.n_solves;
  }

  template <int dim>
  Vector<double> FemBody<dim>::gather(const Vector<double> &values) const
  {
    Vector<double> all(values.size());
    Utilities::MPI::sum(values, comm, all);
    return all;
  }

  template <int dim>
  void FemBody<dim>::stiffness(const Vector<double> &w, Vector<double> &p)
  {
    const auto start = std::chrono::steady_clock::now();
    if (!dual)
      {
        AffineConstraints<double> c;
        make_constraints(c, nullptr, true);
        dual = make_system(c);
      }
    // Same lines, new values: the matrix and preconditioner stay.
    make_constraints(dual->constraints, &w, true);

    TrilinosWrappers::MPI::Vector rhs(owned, comm);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    Vector<double>                       zero(fe.n_dofs_per_cell());
    for (unsigned i = 0; i < surface_cells.size(); ++i)
      {
        surface_cells[i]->get_dof_indices(dofs);
        dual->constraints.distribute_local_to_global(zero, dofs, rhs, surface_cell_matrices[i]);
      }
    rhs.compress(VectorOperation::add);
    solve(*dual, rhs);

    // Consistent reaction forces r = K u on S_c, from the element matrices.
    TrilinosWrappers::MPI::Vector reaction(owned, comm);
    Vector<double>                local(fe.n_dofs_per_cell()), force(fe.n_dofs_per_cell());
    for (unsigned i = 0; i < surface_cells.size(); ++i)
      {
        surface_cells[i]->get_dof_indices(dofs);
        for (unsigned j = 0; j < dofs.size(); ++j)
          local[j] = last_solution[dofs[j]];
        surface_cell_matrices[i].vmult(force, local);
        reaction.add(dofs, force);
      }
    reaction.compress(VectorOperation::add);
    // A hanging node has no equation of its own: its share of the reaction
    // belongs to the nodes it hangs from (the reaction of the constrained system).
    {
      std::vector<types::global_dof_index> masters;
      std::vector<double>                  shares;
      for (const auto i : owned)
        if (const auto *entries = hanging_constraints.get_constraint_entries(i))
          for (const auto &[j, weight] : *entries)
            masters.push_back(j), shares.push_back(weight * reaction[i]);
      TrilinosWrappers::MPI::Vector moved(owned, comm);
      moved.add(masters, shares);
      moved.compress(VectorOperation::add);
      reaction += moved;
    }

    Vector<double> mine(points.size());
    for (const unsigned k : owned_points)
      {
        const Node &node = relevant_nodes.at(k);
        double      r    = 0;
        for (unsigned d = 0; d < dim; ++d)
          r += reaction[node.dofs[d]] * component_3d<dim>(directions[k], d);
        mine[k] = r / areas[k];
      }
    p = gather(mine);
    ++n_applications;
    application_seconds += seconds_since(start);
  }

  template <int dim>
  void FemBody<dim>::compliance(const Vector<double> &p, Vector<double> &w)
  {
    const auto start = std::chrono::steady_clock::now();
    if (!primal)
      primal = make_system(base_constraints);
    // Nodal forces A_k p_k c_k: the lumped surface mass, as the dual reads them.
    TrilinosWrappers::MPI::Vector        rhs(owned, comm);
    std::vector<types::global_dof_index> node_dofs(dim);
    Vector<double>                       force(dim);
    for (const unsigned k : owned_points)
      {
        const Node &node = relevant_nodes.at(k);
        for (unsigned d = 0; d < dim; ++d)
          {
            node_dofs[d] = node.dofs[d];
            force[d]     = areas[k] * p[k] * component_3d<dim>(directions[k], d);
          }
        // Through the constraints: a force on a symmetry-fixed component drops out.
        primal->constraints.distribute_local_to_global(force, node_dofs, rhs);
      }
    rhs.compress(VectorOperation::add);
    solve(*primal, rhs);
    Vector<double> mine(points.size());
    for (const unsigned k : owned_points)
      for (unsigned d = 0; d < dim; ++d)
        mine[k] += last_solution[relevant_nodes.at(k).dofs[d]] * component_3d<dim>(directions[k], d);
    w = gather(mine);
    ++n_applications;
    application_seconds += seconds_since(start);
  }

  template <int dim>
  void FemBody<dim>::write_fields(const std::string &directory, const Vector<double> &pressure,
                                  const Vector<double> &gap, const Vector<double> &contact) const
  {
    // Surface fields on a scalar FE_Q space, matched node by node.
    FE_Q<dim>       scalar_fe(fe.degree);
    DoFHandler<dim> scalar_dofs(*tria);
    scalar_dofs.distribute_dofs(scalar_fe);
    const IndexSet scalar_owned = scalar_dofs.locally_owned_dofs();
    IndexSet       scalar_relevant;
    DoFTools::extract_locally_relevant_dofs(scalar_dofs, scalar_relevant);
    std::map<types::global_dof_index, unsigned> point_of_first_dof;
    for (const auto &[k, node] : relevant_nodes)
      point_of_first_dof[node.dofs[0]] = k;
    TrilinosWrappers::MPI::Vector fields[3];
    for (auto &v : fields)
      v.reinit(scalar_owned, comm);
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell()), sdofs(scalar_fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          typename DoFHandler<dim>::active_cell_iterator scell(&*tria, cell->level(), cell->index(), &scalar_dofs);
          scell->get_dof_indices(sdofs);
          for (unsigned i = 0; i < dofs.size(); ++i)
            {
              const auto [c, base] = fe.system_to_component_index(i);
              const auto it        = point_of_first_dof.find(dofs[i]);
              if (c == 0 && it != point_of_first_dof.end() && scalar_owned.is_element(sdofs[base]))
                {
                  fields[0][sdofs[base]] = 0. - pressure[it->second];
                  fields[1][sdofs[base]] = gap[it->second];
                  fields[2][sdofs[base]] = contact[it->second];
                }
            }
        }
    TrilinosWrappers::MPI::Vector ghosted[3];
    for (unsigned f = 0; f < 3; ++f)
      {
        fields[f].compress(VectorOperation::insert);
        ghosted[f].reinit(scalar_owned, scalar_relevant, comm);
        ghosted[f] = fields[f];
      }

    // The stress tensor's components and the von Mises stress at the cell
    // centres (cell data: the stress of Q1 is discontinuous anyway).
    const unsigned int         n_cells = tria->n_active_cells();
    std::vector<Vector<float>> sigma(dim * (dim + 1) / 2, Vector<float>(n_cells));
    std::vector<std::string>   sigma_names;
    for (unsigned i = 0; i < dim; ++i)
      for (unsigned j = i; j < dim; ++j)
        sigma_names.push_back("stress_" + std::to_string(i + 1) + std::to_string(j + 1));
    Vector<float>        von_mises(n_cells), subdomain(n_cells);
    const QMidpoint<dim> midpoint;
    FEValues<dim>        fv(mapping, fe, midpoint, update_gradients);
    std::vector<Tensor<2, dim>> grad(1);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fv.reinit(cell);
          fv[FEValuesExtractors::Vector(0)].get_function_gradients(last_solution, grad);
          const SymmetricTensor<2, dim> s =
            stress(grad[0], scene.material.shear_modulus, scene.material.poisson_ratio);
          const SymmetricTensor<2, dim> dev = deviator(s);
          const unsigned                c   = cell->active_cell_index();
          von_mises[c]                      = std::sqrt(1.5 * (dev * dev));
          unsigned k                        = 0;
          for (unsigned i = 0; i < dim; ++i)
            for (unsigned j = i; j < dim; ++j)
              sigma[k++][c] = s[i][j];
          subdomain[c] = tria->locally_owned_subdomain();
        }

    DataOut<dim> data_out;
    data_out.attach_dof_handler(dof_handler);
    std::vector<std::string> names(dim, "displacement");
    std::vector<DataComponentInterpretation::DataComponentInterpretation> kinds(
      dim, DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(last_solution, names, DataOut<dim>::type_dof_data, kinds);
    data_out.add_data_vector(scalar_dofs, ghosted[0], "contact_pressure");
    data_out.add_data_vector(scalar_dofs, ghosted[1], "gap");
    data_out.add_data_vector(scalar_dofs, ghosted[2], "contact_set");
    data_out.add_data_vector(von_mises, "von_mises");
    for (unsigned k = 0; k < sigma.size(); ++k)
      data_out.add_data_vector(sigma[k], sigma_names[k]);
    data_out.add_data_vector(subdomain, "subdomain");
    data_out.build_patches(mapping, fe.degree);
    // Each rank its piece, rank 0 the record; each file whole or not at all.
    const unsigned    rank  = Utilities::MPI::this_mpi_process(comm);
    const std::string piece = "volume_00." + std::to_string(rank) + ".vtu";
    write_file_atomically(directory + "/" + piece,
                          [&](std::ostream &out) { data_out.write_vtu(out); });
    if (rank == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned r = 0; r < Utilities::MPI::n_mpi_processes(comm); ++r)
          pieces.push_back("volume_00." + std::to_string(r) + ".vtu");
        write_file_atomically(directory + "/volume_00.pvtu",
                              [&](std::ostream &out) { data_out.write_pvtu_record(out, pieces); });
      }
  }

  template class FemBody<2>;
  template class FemBody<3>;
} // namespace dualcontact
