#include <dcmpm/plugins/registry.templates.h>
#include <dcmpm/shape_functions/interface.h>

namespace dcmpm
{
  namespace ShapeFunctions
  {
    template <int dim>
    std::unique_ptr<Interface<dim>>
    create(const BackgroundGrid<dim> &grid, const Parameters &parameters)
    {
      std::unique_ptr<Interface<dim>> functions =
        Registry::find(parameters.algorithm.shape_functions, "shape functions")
          .template create<dim>();
      functions->initialize(grid, parameters);
      return functions;
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
    template std::unique_ptr<Interface<1>>
    create<1>(const BackgroundGrid<1> &, const Parameters &);
    template std::unique_ptr<Interface<2>>
    create<2>(const BackgroundGrid<2> &, const Parameters &);
    template std::unique_ptr<Interface<3>>
    create<3>(const BackgroundGrid<3> &, const Parameters &);
  } // namespace ShapeFunctions

  template class Plugins::Registry<ShapeFunctions::Interface>;
} // namespace dcmpm
