#ifndef dcmpm_mass_matrix_lumped_h
#define dcmpm_mass_matrix_lumped_h

#include <dcmpm/mass_matrix/interface.h>

namespace dcmpm
{
  namespace MassMatrix
  {
    /**
     * m_ij = m_i delta_ij (eq. 8): the node equations are solved node by
     * node, u_i^n = p_i / m_i (eq. 13) and u_i^L = u_i^n + dt f_i / m_i
     * (eq. 9), at the nodes with mass.
     */
    template <int dim>
    class Lumped : public Interface<dim>
    {
    public:
      void
      initialize(const BackgroundGrid<dim>        &grid,
                 const Parameters                 &parameters,
                 const std::vector<unsigned char> &constrained,
                 const MPI_Comm                    communicator) override;

      void
      reinit(const BackgroundGrid<dim>        &grid,
             const std::vector<unsigned char> &constrained,
             const MPI_Comm                    communicator) override;

      void
      assemble(const BackgroundGrid<dim> &,
               const ParticleStore<dim> &,
               const Transfer<dim> &,
               const NodeFields<dim> &,
               const DistributionCoefficients &) override
      {}

      void
      project_velocities(NodeFields<dim> &nodes) override;

      void
      solve_lagrangian_velocities(NodeFields<dim> &nodes,
                                  const double     dt) override;

      double
      energy_norm(const std::vector<Tensor<1, dim>> &du,
                  const std::vector<double> &lumped_mass) const override;

      double
      entry(const unsigned int     i,
            const unsigned int     j,
            const NodeFields<dim> &nodes) const override;

      std::string
      description() const override;

    private:
      /// The mesh: its owned nodes and communicator.
      const BackgroundGrid<dim> *grid = nullptr;
    };
  } // namespace MassMatrix
} // namespace dcmpm

#endif
