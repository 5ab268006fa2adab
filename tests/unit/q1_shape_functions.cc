// dcmpm's written-out Q1 basis (include/dcmpm/grid/shape_functions.h) against
// deal.II's FE_Q<dim>(1): values and reference gradients at random points
// agree to round-off, so shape function i is deal.II's shape function i, and
// the DoFHandler numbers the nodes of a cell in vertex order. On a distorted
// mesh the real-space gradients of BackgroundGrid agree with FEValues
// (MappingQ1) at random points.

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/grid/shape_functions.h>

#include <deal.II/base/quadrature.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <random>

#include "../tests.h"

using namespace dcmpm;

template <int dim>
void
check()
{
  const FE_Q<dim>                  fe(1);
  std::mt19937                     random(3);
  std::uniform_real_distribution<> unit(0, 1);
  double                           value_error = 0, gradient_error = 0;
  for (unsigned int k = 0; k < 100; ++k)
    {
      Point<dim> xi;
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = unit(random);
      double         values[Q1<dim>::n_nodes];
      Tensor<1, dim> gradients[Q1<dim>::n_nodes];
      Q1<dim>::evaluate(xi, values, gradients);
      for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
        {
          value_error =
            std::max(value_error, std::abs(values[i] - fe.shape_value(i, xi)));
          gradient_error =
            std::max(gradient_error,
                     (gradients[i] - fe.shape_grad(i, xi)).norm());
        }
    }

  MeshParameters mesh;
  mesh.lower_corner.assign(dim, 0.0);
  mesh.upper_corner.assign(dim, 1.0);
  mesh.subdivisions.assign(dim, 3);
  mesh.random_distortion = 0.2;
  const BackgroundGrid<dim> grid(mesh, ".", MPI_COMM_WORLD);
  MappingQ1<dim>            mapping;
  unsigned int              numbering_errors    = 0;
  double                    real_gradient_error = 0, jacobian_error = 0;
  std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
  for (const auto &cell : grid.get_dof_handler().active_cell_iterators())
    {
      const unsigned int c = cell->active_cell_index();
      cell->get_dof_indices(dofs);
      for (unsigned int v = 0; v < Q1<dim>::n_nodes; ++v)
        if (dofs[v] != grid.cell_nodes(c)[v] ||
            grid.node_position(dofs[v]).distance(cell->vertex(v)) > 1e-14)
          ++numbering_errors;

      Point<dim> xi;
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = unit(random);
      const Quadrature<dim> point(std::vector<Point<dim>>{xi},
                                  std::vector<double>{1.0});
      FEValues<dim>         fe_values(mapping,
                              fe,
                              point,
                              update_gradients | update_JxW_values);
      fe_values.reinit(cell);
      double         values[Q1<dim>::n_nodes];
      Tensor<1, dim> gradients[Q1<dim>::n_nodes];
      const double   det =
        grid.shape_values_and_gradients(c, xi, values, gradients);
      jacobian_error =
        std::max(jacobian_error, std::abs(det - fe_values.JxW(0)));
      for (unsigned int i = 0; i < Q1<dim>::n_nodes; ++i)
        real_gradient_error =
          std::max(real_gradient_error,
                   (gradients[i] - fe_values.shape_grad(i, 0)).norm());
    }

  deallog << dim << "D: values agree with FE_Q(1) to 1e-14: "
          << yes_no(value_error < 1e-14) << std::endl;
  deallog << dim << "D: reference gradients agree to 1e-14: "
          << yes_no(gradient_error < 1e-14) << std::endl;
  deallog << dim << "D: cell node numbering differs from the DoFHandler: "
          << numbering_errors << std::endl;
  deallog << dim
          << "D: real gradients on a distorted mesh agree with FEValues to "
             "1e-10: "
          << yes_no(real_gradient_error < 1e-10) << std::endl;
  deallog << dim << "D: Jacobian determinants agree to 1e-12: "
          << yes_no(jacobian_error < 1e-12) << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  check<1>();
  check<2>();
  check<3>();
}
