#include <dcmpm/mass_matrix/interface.h>
#include <dcmpm/plugins/registry.templates.h>

namespace dcmpm
{
  namespace MassMatrix
  {
    template <int dim>
    void
    Interface<dim>::save_node_state(const unsigned int,
                                    std::vector<char> &) const
    {}



    template <int dim>
    void
    Interface<dim>::load_node_states(const std::vector<char> &)
    {}



    template <int dim>
    std::unique_ptr<Interface<dim>>
    create(const BackgroundGrid<dim>        &grid,
           const Parameters                 &parameters,
           const std::vector<unsigned char> &constrained,
           const MPI_Comm                    communicator)
    {
      std::unique_ptr<Interface<dim>> matrix =
        Registry::find(parameters.algorithm.mass_matrix, "mass matrix")
          .template create<dim>();
      matrix->initialize(grid, parameters, constrained, communicator);
      return matrix;
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
#define DCMPM_INSTANTIATE(dim)                          \
  template std::unique_ptr<Interface<dim>> create<dim>( \
    const BackgroundGrid<dim> &,                        \
    const Parameters &,                                 \
    const std::vector<unsigned char> &,                 \
    const MPI_Comm);
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace MassMatrix

  template class Plugins::Registry<MassMatrix::Interface>;
} // namespace dcmpm
