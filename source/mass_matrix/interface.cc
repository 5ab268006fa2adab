#include <dcmpm/mass_matrix/consistent.h>
#include <dcmpm/mass_matrix/lumped.h>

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
           const MassMatrixType              type,
           const ConsistentMassParameters   &parameters,
           const std::vector<unsigned char> &constrained,
           const MPI_Comm                    communicator)
    {
      if (type == MassMatrixType::consistent)
        return std::make_unique<Consistent<dim>>(grid,
                                                 parameters,
                                                 constrained,
                                                 communicator);
      return std::make_unique<Lumped<dim>>(grid);
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
#define DCMPM_INSTANTIATE(dim)                          \
  template std::unique_ptr<Interface<dim>> create<dim>( \
    const BackgroundGrid<dim> &,                        \
    const MassMatrixType,                               \
    const ConsistentMassParameters &,                   \
    const std::vector<unsigned char> &,                 \
    const MPI_Comm);
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace MassMatrix
} // namespace dcmpm
