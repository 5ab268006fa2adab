// A node field declared in one place reaches the reset, the exchange of
// P2G sums and the grid output without any other edit (the node-field half
// of doc/architecture.md's registries; unit/material_plugin does the
// particle half):
//  - declare_field() adds a scalar "test_heat" and a vector "test_flux";
//    reinit() sizes both and sets them to zero;
//  - the particle-sum exchange layout grows by exactly the declared
//    components (1 + dim) and carries the values of the new fields through
//    pack and unpack (a value written into the buffer comes back at its
//    node);
//  - a copy of the fields keeps the declared ones;
//  - a second field of the same name is refused;
//  - the grid VTU file holds the new field under its output name, a vector
//    as one scalar per component, and no array for a field without one.

#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/output/output_writer.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/node_fields.h>

#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Parameters         parameters = Parameters::read_string(R"(
set Dimension = 2
subsection Mesh
  set Subdivisions = 3
end
subsection Output
  set Directory = results-node-field-registry
  set Overwrite = true
  set Write particles = false
end
)");
  BackgroundGrid<2>  grid(parameters.mesh, ".", MPI_COMM_SELF);
  const unsigned int n_nodes = grid.n_nodes();

  NodeFields<2>      nodes;
  const unsigned int n_core = nodes.n_particle_sum_components();
  const unsigned int heat =
    nodes.declare_field<double>("test_heat",
                                NodeFieldFlags::particle_sum |
                                  NodeFieldFlags::output,
                                "test_heat");
  const unsigned int flux =
    nodes.declare_field<Tensor<1, 2>>("test_flux",
                                      NodeFieldFlags::particle_sum |
                                        NodeFieldFlags::output,
                                      "test_flux");
  nodes.declare_field<double>("test_scratch", NodeFieldFlags::none);
  nodes.reinit(n_nodes);

  bool zero = nodes.field<double>(heat).size() == n_nodes &&
              nodes.field<Tensor<1, 2>>(flux).size() == n_nodes;
  for (unsigned int i = 0; i < n_nodes; ++i)
    zero &= nodes.field<double>(heat)[i] == 0 &&
            nodes.field<Tensor<1, 2>>(flux)[i].norm() == 0;
  deallog << "declared fields sized and zero after reinit: " << yes_no(zero)
          << std::endl;
  deallog << "exchange layout grows by 1 + dim numbers per node: "
          << yes_no(nodes.n_particle_sum_components() == n_core + 3)
          << std::endl;

  // Through the exchange buffer: set values, pack, change the buffer as
  // the sum over processes would, unpack.
  for (unsigned int i = 0; i < n_nodes; ++i)
    {
      nodes.field<double>(heat)[i]          = i;
      nodes.field<Tensor<1, 2>>(flux)[i][1] = -2.0 * i;
    }
  std::vector<double> buffer;
  nodes.pack_particle_sums(buffer, n_nodes);
  for (double &b : buffer)
    b *= 2;
  nodes.unpack_particle_sums(buffer, n_nodes);
  bool carried = true;
  for (unsigned int i = 0; i < n_nodes; ++i)
    carried &= nodes.field<double>(heat)[i] == 2.0 * i &&
               nodes.field<Tensor<1, 2>>(flux)[i][1] == -4.0 * i &&
               nodes.field<Tensor<1, 2>>(flux)[i][0] == 0;
  deallog << "declared fields carried through pack and unpack: "
          << yes_no(carried) << std::endl;

  const NodeFields<2> copy(nodes);
  deallog << "a copy keeps the declared fields: "
          << yes_no(copy.field_index("test_heat") == heat &&
                    copy.field<double>(heat)[n_nodes - 1] ==
                      2.0 * (n_nodes - 1))
          << std::endl;

  bool refused = false;
  try
    {
      nodes.declare_field<double>("test_heat", NodeFieldFlags::none);
    }
  catch (const ExceptionBase &)
    {
      refused = true;
    }
  deallog << "a second field named test_heat is refused: " << yes_no(refused)
          << std::endl;

  // The grid file of one snapshot.
  DistributionCoefficients coefficients;
  coefficients.compute(nodes.mass,
                       nodes.touched,
                       grid.adjacency_offsets,
                       grid.adjacency_indices,
                       0.04,
                       true,
                       grid.n_owned_nodes());
  ParticleStore<2> particles;
  OutputWriter<2>  writer(parameters.output);
  writer.write(0, 0.0, grid, particles, nodes, coefficients);
  std::ifstream      in("results-node-field-registry/grid-00000.vtu");
  std::ostringstream text;
  text << in.rdbuf();
  const auto has = [&text](const std::string &name) {
    return text.str().find("Name=\"" + name + "\"") != std::string::npos;
  };
  deallog << "grid file has test_heat, test_flux_x, test_flux_y: "
          << yes_no(has("test_heat") && has("test_flux_x") &&
                    has("test_flux_y"))
          << std::endl;
  deallog << "and no array for the field without an output name: "
          << yes_no(!has("test_scratch") && !has("")) << std::endl;
}
