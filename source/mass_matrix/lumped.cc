#include <dcmpm/grid/background_grid.h>
#include <dcmpm/mass_matrix/lumped.h>

namespace dcmpm
{
  namespace MassMatrix
  {
    template <int dim>
    void
    Lumped<dim>::initialize(const BackgroundGrid<dim> &grid,
                            const Parameters &,
                            const std::vector<unsigned char> &,
                            const MPI_Comm)
    {
      this->grid = &grid;
    }



    template <int dim>
    void
    Lumped<dim>::reinit(const BackgroundGrid<dim> &grid,
                        const std::vector<unsigned char> &,
                        const MPI_Comm)
    {
      this->grid = &grid;
    }



    template <int dim>
    void
    Lumped<dim>::project_velocities(NodeFields<dim> &nodes)
    {
      for (unsigned int i = 0; i < nodes.mass.size(); ++i)
        if (nodes.mass[i] > 0)
          nodes.velocity[i] = nodes.momentum[i] / nodes.mass[i];
    }



    template <int dim>
    void
    Lumped<dim>::solve_lagrangian_velocities(NodeFields<dim> &nodes,
                                             const double     dt)
    {
      for (unsigned int i = 0; i < nodes.mass.size(); ++i)
        if (nodes.mass[i] > 0)
          nodes.lagrangian_velocity[i] =
            nodes.velocity[i] +
            (dt / nodes.mass[i]) *
              (nodes.internal_force[i] + nodes.external_force[i]);
    }



    template <int dim>
    double
    Lumped<dim>::energy_norm(const std::vector<Tensor<1, dim>> &du,
                             const std::vector<double> &lumped_mass) const
    {
      double sum = 0;
      for (unsigned int i = 0; i < grid->n_owned_nodes(); ++i)
        sum += lumped_mass[i] * du[i].norm_square();
      return Utilities::MPI::sum(sum, grid->get_communicator());
    }



    template <int dim>
    double
    Lumped<dim>::entry(const unsigned int     i,
                       const unsigned int     j,
                       const NodeFields<dim> &nodes) const
    {
      return (i == j ? nodes.mass[i] : 0.0);
    }



    template <int dim>
    std::string
    Lumped<dim>::description() const
    {
      return "lumped mass";
    }



    template class Lumped<1>;
    template class Lumped<2>;
    template class Lumped<3>;

    DCMPM_REGISTER_MASS_MATRIX(Lumped,
                               "lumped",
                               "the row-sum diagonal (eq. 7): the node solves "
                               "are divisions")
  } // namespace MassMatrix
} // namespace dcmpm
