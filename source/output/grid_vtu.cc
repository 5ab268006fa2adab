#include <dcmpm/grid/background_grid.h>
#include <dcmpm/output/grid_vtu.h>

#include <deal.II/base/numbers.h>

#include <array>
#include <cstdint>

#include "vtu_format.h"

namespace dcmpm
{
  namespace GridVtu
  {
    using VtuFormat::write_array;

    namespace
    {
      // VTK's cell type and its vertex order in terms of deal.II's
      // lexicographic one (a quadrilateral's vertices 2 and 3 and a
      // hexahedron's 2, 3 and 6, 7 are swapped: VTK goes round the face).
      template <int dim>
      struct CellType;
      template <>
      struct CellType<1>
      {
        static constexpr std::uint8_t            vtk = 3; // VTK_LINE
        static constexpr std::array<unsigned, 2> order{{0, 1}};
      };
      template <>
      struct CellType<2>
      {
        static constexpr std::uint8_t            vtk = 9; // VTK_QUAD
        static constexpr std::array<unsigned, 4> order{{0, 1, 3, 2}};
      };
      template <>
      struct CellType<3>
      {
        static constexpr std::uint8_t            vtk = 12; // VTK_HEXAHEDRON
        static constexpr std::array<unsigned, 8> order{
          {0, 1, 3, 2, 4, 5, 7, 6}};
      };
    } // namespace



    template <int dim>
    void
    write(std::ostream                 &out,
          const BackgroundGrid<dim>    &grid,
          const std::vector<NodeArray> &arrays,
          const bool                    parallel,
          const unsigned int            process)
    {
      // The nodes of the locally owned cells, numbered as they are met.
      std::vector<unsigned int> point_of(grid.n_nodes(),
                                         numbers::invalid_unsigned_int);
      std::vector<unsigned int> nodes;
      std::vector<std::int64_t> connectivity, offsets;
      for (unsigned int c = 0; c < grid.n_cells(); ++c)
        if (grid.is_locally_owned(c))
          {
            const auto &cell = grid.cell_nodes(c);
            for (const unsigned int v : CellType<dim>::order)
              {
                const unsigned int i = cell[v];
                if (point_of[i] == numbers::invalid_unsigned_int)
                  {
                    point_of[i] = nodes.size();
                    nodes.push_back(i);
                  }
                connectivity.push_back(point_of[i]);
              }
            offsets.push_back(connectivity.size());
          }
      const std::size_t n_points = nodes.size(), n_cells = offsets.size();

      VtuFormat::write_header(out, "UnstructuredGrid");
      out << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n_points
          << "\" NumberOfCells=\"" << n_cells << "\">\n      <Points>\n";
      std::vector<double> points(3 * n_points, 0.0);
      for (std::size_t k = 0; k < n_points; ++k)
        for (unsigned int d = 0; d < dim; ++d)
          points[3 * k + d] = grid.node_position(nodes[k])[d];
      write_array(out, "Float64", "", 3, points);
      out << "      </Points>\n      <Cells>\n";
      write_array(out, "Int64", "connectivity", 1, connectivity);
      write_array(out, "Int64", "offsets", 1, offsets);
      write_array(out,
                  "UInt8",
                  "types",
                  1,
                  std::vector<std::uint8_t>(n_cells, CellType<dim>::vtk));
      out << "      </Cells>\n      <PointData>\n";
      std::vector<double> values(n_points);
      for (const NodeArray &array : arrays)
        {
          for (std::size_t k = 0; k < n_points; ++k)
            values[k] = array.values[nodes[k]];
          write_array(out, "Float64", array.name, 1, values);
        }
      if (parallel)
        {
          // The owners' copies count; the others are duplicates
          // (vtkDataSetAttributes::DUPLICATEPOINT = 1).
          std::vector<std::uint8_t> ghost(n_points);
          for (std::size_t k = 0; k < n_points; ++k)
            ghost[k] = nodes[k] < grid.n_owned_nodes() ? 0 : 1;
          write_array(out, "UInt8", "vtkGhostType", 1, ghost);
        }
      out << "      </PointData>\n";
      if (parallel)
        {
          out << "      <CellData>\n";
          write_array(out,
                      "Int32",
                      "subdomain",
                      1,
                      std::vector<std::int32_t>(n_cells, process));
          out << "      </CellData>\n";
        }
      out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    }



    void
    write_record(std::ostream                   &out,
                 const std::vector<std::string> &pieces,
                 const std::vector<std::string> &names)
    {
      VtuFormat::write_header(out, "PUnstructuredGrid");
      out << "  <PUnstructuredGrid GhostLevel=\"0\">\n    <PPoints>\n";
      VtuFormat::write_record_array(out, "Float64", "", 3);
      out << "    </PPoints>\n    <PPointData>\n";
      for (const std::string &name : names)
        VtuFormat::write_record_array(out, "Float64", name, 1);
      VtuFormat::write_record_array(out, "UInt8", "vtkGhostType", 1);
      out << "    </PPointData>\n    <PCellData>\n";
      VtuFormat::write_record_array(out, "Int32", "subdomain", 1);
      out << "    </PCellData>\n";
      for (const std::string &piece : pieces)
        out << "    <Piece Source=\"" << piece << "\"/>\n";
      out << "  </PUnstructuredGrid>\n</VTKFile>\n";
    }



    template void
    write<1>(std::ostream &,
             const BackgroundGrid<1> &,
             const std::vector<NodeArray> &,
             const bool,
             const unsigned int);
    template void
    write<2>(std::ostream &,
             const BackgroundGrid<2> &,
             const std::vector<NodeArray> &,
             const bool,
             const unsigned int);
    template void
    write<3>(std::ostream &,
             const BackgroundGrid<3> &,
             const std::vector<NodeArray> &,
             const bool,
             const unsigned int);
  } // namespace GridVtu
} // namespace dcmpm
