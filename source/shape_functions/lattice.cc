#include <dcmpm/base/exceptions.h>
#include <dcmpm/grid/background_grid.h>

#include "lattice.h"

#include <deal.II/base/mpi.h>

#include <cmath>
#include <limits>

namespace dcmpm
{
  namespace ShapeFunctions
  {
    template <int dim>
    void
    Lattice<dim>::build(const BackgroundGrid<dim> &grid,
                        const std::string         &who,
                        const unsigned int         min_cells)
    {
      const MPI_Comm comm = grid.get_communicator();
      DCMPM_CHECK_INPUT(Utilities::MPI::min(grid.all_cells_cartesian() ? 1 : 0,
                                            comm) == 1,
                        "Algorithm/Shape functions = "
                          << who
                          << " needs a mesh of axis-aligned "
                             "cells (a box); this mesh has "
                             "others.");
      // The cell size from the cells this process holds, then the
      // smallest and largest over all processes: they must agree.
      Tensor<1, dim> smallest, largest;
      Point<dim>     lower, upper;
      for (unsigned int d = 0; d < dim; ++d)
        {
          smallest[d] = std::numeric_limits<double>::max();
          largest[d]  = 0;
          lower[d]    = std::numeric_limits<double>::max();
          upper[d]    = -std::numeric_limits<double>::max();
        }
      for (unsigned int c = 0; c < grid.n_cells(); ++c)
        if (grid.owner(c) != numbers::invalid_unsigned_int)
          {
            const auto      &cell_nodes = grid.cell_nodes(c);
            const Point<dim> first      = grid.node_position(cell_nodes[0]);
            const Point<dim> last =
              grid.node_position(cell_nodes[cell_nodes.size() - 1]);
            for (unsigned int d = 0; d < dim; ++d)
              {
                // deal.II's vertex 0 and 2^dim - 1 are opposite corners
                // (in either order on a cell of a file's mesh).
                const double size = std::abs(last[d] - first[d]);
                smallest[d]       = std::min(smallest[d], size);
                largest[d]        = std::max(largest[d], size);
              }
          }
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = std::min(lower[d], grid.node_position(i)[d]);
            upper[d] = std::max(upper[d], grid.node_position(i)[d]);
          }
      std::size_t expected = 1;
      for (unsigned int d = 0; d < dim; ++d)
        {
          smallest[d] = Utilities::MPI::min(smallest[d], comm);
          largest[d]  = Utilities::MPI::max(largest[d], comm);
          lower[d]    = Utilities::MPI::min(lower[d], comm);
          upper[d]    = Utilities::MPI::max(upper[d], comm);
          DCMPM_CHECK_INPUT(largest[d] - smallest[d] <= 1e-9 * largest[d],
                            "Algorithm/Shape functions = "
                              << who
                              << " needs cells of one size; this mesh's "
                                 "cells are from "
                              << smallest[d] << " to " << largest[d]
                              << " long in direction " << d << ".");
          h[d]         = largest[d];
          inverse_h[d] = 1 / h[d];
          origin[d]    = lower[d];
          n_cells[d]   = static_cast<unsigned int>(
            std::lround((upper[d] - lower[d]) / h[d]));
          DCMPM_CHECK_INPUT(n_cells[d] >= min_cells,
                            "Algorithm/Shape functions = "
                              << who << " needs at least " << min_cells
                              << " cells in each direction; this mesh has "
                              << n_cells[d] << " in direction " << d << ".");
          expected *= n_cells[d] + 1;
        }
      // A box of equal cells has (n + 1)^dim nodes; fewer or more mean a
      // mesh with holes or hanging nodes.
      DCMPM_CHECK_INPUT(grid.n_global_nodes() == expected,
                        "Algorithm/Shape functions = "
                          << who
                          << " needs a mesh of equal cells filling a box "
                             "(no holes, no hanging nodes); this mesh has "
                          << grid.n_global_nodes() << " nodes where its box "
                          << "would have " << expected << ".");
      nodes.assign(expected, numbers::invalid_unsigned_int);
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        {
          std::array<unsigned int, dim> k;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double s =
                (grid.node_position(i)[d] - origin[d]) * inverse_h[d];
              k[d] = static_cast<unsigned int>(std::lround(s));
              Assert(std::abs(s - k[d]) < 1e-6, ExcInternalError());
            }
          unsigned int flat = 0;
          for (int d = dim - 1; d >= 0; --d)
            flat = flat * (n_cells[d] + 1) + k[d];
          nodes[flat] = i;
        }
    }



    template class Lattice<1>;
    template class Lattice<2>;
    template class Lattice<3>;
  } // namespace ShapeFunctions
} // namespace dcmpm
