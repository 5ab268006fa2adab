#ifndef dcmpm_output_grid_vtu_h
#define dcmpm_output_grid_vtu_h

#include <ostream>
#include <string>
#include <vector>

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;

  /**
   * The grid files for ParaView, written by dcmpm itself: a VTK XML
   * UnstructuredGrid of the process's locally owned cells with one point
   * per node (not one per cell corner, as deal.II's DataOut patches), so
   * that a node field summed over the points (the node masses) is the
   * nodes' sum, and every node field in double precision (Float64). On
   * several processes the nodes a piece has but does not own carry
   * vtkGhostType = 1 (a duplicate point), which ParaView's filters skip,
   * and the cells the `subdomain` of their process.
   */
  namespace GridVtu
  {
    /// A scalar node field: one value per local node of the grid.
    struct NodeArray
    {
      std::string         name;
      std::vector<double> values;
    };

    /**
     * Write the locally owned cells of @p grid and their nodes with
     * @p arrays; @p parallel adds vtkGhostType and `subdomain` (the
     * process @p process).
     */
    template <int dim>
    void
    write(std::ostream                 &out,
          const BackgroundGrid<dim>    &grid,
          const std::vector<NodeArray> &arrays,
          const bool                    parallel,
          const unsigned int            process);

    /// The .pvtu record that joins the process files @p pieces with the
    /// node fields @p names.
    void
    write_record(std::ostream                   &out,
                 const std::vector<std::string> &pieces,
                 const std::vector<std::string> &names);
  } // namespace GridVtu
} // namespace dcmpm

#endif
