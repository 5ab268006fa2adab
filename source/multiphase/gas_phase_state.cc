#include <dcmpm/base/exceptions.h>
#include <dcmpm/multiphase/gas_phase.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>

// The gas phase's node state when it leaves the process's memory: per cell
// through a repartition of the mesh, and as gas.bin in a checkpoint. The
// rest of the plugin (the coupled step) is in gas_phase.cc.

namespace dcmpm
{
  namespace Multiphase
  {
    template <int dim>
    unsigned int
    GasPhase<dim>::cell_state_size() const
    {
      // Before initialize() (the first balance of the constructor) there
      // is no state to move.
      return dual ? Q1<dim>::n_nodes * (dim + 2) * sizeof(double) : 0;
    }



    template <int dim>
    void
    GasPhase<dim>::pack_cell(const StepPlugins::StepState<dim> &state,
                             const unsigned int                 cell,
                             std::vector<char>                 &bytes) const
    {
      if (!dual)
        return;
      for (const unsigned int i : state.grid.cell_nodes(cell))
        {
          double values[dim + 2];
          values[0] = gas_density[i];
          values[1] = gas_material_density[i];
          for (unsigned int d = 0; d < dim; ++d)
            values[2 + d] = gas_velocity[i][d];
          const char *begin = reinterpret_cast<const char *>(values);
          bytes.insert(bytes.end(), begin, begin + sizeof(values));
        }
    }



    template <int dim>
    void
    GasPhase<dim>::unpack_cell(StepPlugins::StepState<dim> &state,
                               const unsigned int           cell,
                               const char                  *bytes)
    {
      if (!dual)
        return;
      if (!receiving)
        {
          // The first cell of the new partition: the arrays in the new
          // numbering (the grid is renumbered already).
          receiving            = true;
          const unsigned int n = state.grid.n_nodes();
          gas_density.assign(n, 0.0);
          gas_material_density.assign(n, initial_density);
          gas_velocity.assign(n, Tensor<1, dim>());
        }
      for (const unsigned int i : state.grid.cell_nodes(cell))
        {
          double values[dim + 2];
          std::memcpy(values, bytes, sizeof(values));
          bytes += sizeof(values);
          gas_density[i]          = values[0];
          gas_material_density[i] = values[1];
          for (unsigned int d = 0; d < dim; ++d)
            gas_velocity[i][d] = values[2 + d];
        }
    }



    template <int dim>
    void
    GasPhase<dim>::after_repartition(StepPlugins::StepState<dim> &state)
    {
      if (!dual)
        return;
      const unsigned int n = state.grid.n_nodes();
      if (!receiving)
        {
          // No cell came to this process.
          gas_density.assign(n, 0.0);
          gas_material_density.assign(n, initial_density);
          gas_velocity.assign(n, Tensor<1, dim>());
        }
      receiving = false;
      // Every owned node lies in an owned cell; the ghosts from the owners.
      state.grid.update_ghosts(gas_density.data(), 1);
      state.grid.update_ghosts(gas_material_density.data(), 1);
      state.grid.update_ghosts(reinterpret_cast<double *>(gas_velocity.data()),
                               dim);
      set_up_mesh_data(state);
    }



    template <int dim>
    void
    GasPhase<dim>::save_checkpoint(const StepPlugins::StepState<dim> &state,
                                   const std::string &directory) const
    {
      // Per owned node: position, rho_g, rho_g^0, u_g.
      constexpr unsigned int per_node = 2 * dim + 2;
      std::vector<double>    local;
      for (unsigned int i = 0; i < state.grid.n_owned_nodes(); ++i)
        {
          for (unsigned int d = 0; d < dim; ++d)
            local.push_back(state.grid.node_position(i)[d]);
          local.push_back(gas_density[i]);
          local.push_back(gas_material_density[i]);
          for (unsigned int d = 0; d < dim; ++d)
            local.push_back(gas_velocity[i][d]);
        }
      const std::vector<std::vector<double>> parts =
        Utilities::MPI::gather(state.communicator, local, 0);
      std::string message;
      if (Utilities::MPI::this_mpi_process(state.communicator) == 0)
        {
          std::uint64_t n = 0;
          for (const auto &part : parts)
            n += part.size() / per_node;
          std::ofstream       out(directory + "/gas.bin", std::ios::binary);
          const char          magic[16] = "dcmpm-gas-1";
          const std::uint64_t header[2] = {dim, n};
          out.write(magic, sizeof(magic));
          out.write(reinterpret_cast<const char *>(header), sizeof(header));
          for (const auto &part : parts)
            out.write(reinterpret_cast<const char *>(part.data()),
                      part.size() * sizeof(double));
          if (!out)
            message = "Cannot write the gas state <" + directory +
                      "/gas.bin> of the checkpoint.";
        }
      message = Utilities::MPI::broadcast(state.communicator, message, 0);
      DCMPM_CHECK_INPUT(message.empty(), message);
    }



    template <int dim>
    void
    GasPhase<dim>::load_checkpoint(StepPlugins::StepState<dim> &state,
                                   const std::string           &directory)
    {
      constexpr unsigned int per_node = 2 * dim + 2;
      const std::string      file     = directory + "/gas.bin";
      std::ifstream          in(file, std::ios::binary);
      char                   magic[16] = {};
      std::uint64_t          header[2] = {0, 0};
      in.read(magic, sizeof(magic));
      in.read(reinterpret_cast<char *>(header), sizeof(header));
      DCMPM_CHECK_INPUT(in && std::string(magic) == "dcmpm-gas-1" &&
                          header[0] == dim,
                        "The checkpoint <"
                          << directory
                          << "> has no gas state gas.bin of this dimension "
                             "(was it written with 'Gas/Enabled = true'?).");
      std::vector<double> records(header[1] * per_node);
      in.read(reinterpret_cast<char *>(records.data()),
              records.size() * sizeof(double));
      DCMPM_CHECK_INPUT(in && header[1] == state.grid.n_global_nodes(),
                        "The gas state <"
                          << file << "> does not match the mesh (" << header[1]
                          << " nodes instead of " << state.grid.n_global_nodes()
                          << ").");
      // The nodes by position, in units of a millionth of the smallest
      // cell (the mesh is the saved one: its vertices are the same).
      const double quantum = 1e-6 * state.grid.minimum_cell_size();
      const auto   key     = [quantum](const double *x) {
        std::array<long long, dim> k;
        for (unsigned int d = 0; d < dim; ++d)
          k[d] = std::llround(x[d] / quantum);
        return k;
      };
      std::map<std::array<long long, dim>, std::uint64_t> index;
      for (std::uint64_t r = 0; r < header[1]; ++r)
        index[key(&records[r * per_node])] = r;
      for (unsigned int i = 0; i < state.grid.n_nodes(); ++i)
        {
          double x[dim];
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = state.grid.node_position(i)[d];
          const auto found = index.find(key(x));
          DCMPM_CHECK_INPUT(found != index.end(),
                            "The gas state <" << file << "> has no node at ("
                                              << state.grid.node_position(i)
                                              << ").");
          const double *record    = &records[found->second * per_node];
          gas_density[i]          = record[dim];
          gas_material_density[i] = record[dim + 1];
          for (unsigned int d = 0; d < dim; ++d)
            gas_velocity[i][d] = record[dim + 2 + d];
        }
      fractions_set = true;
    }



    // Only the members defined here: the class is instantiated in
    // gas_phase.cc.
#define DCMPM_INSTANTIATE(dim)                                                \
  template unsigned int GasPhase<dim>::cell_state_size() const;               \
  template void GasPhase<dim>::pack_cell(const StepPlugins::StepState<dim> &, \
                                         const unsigned int,                  \
                                         std::vector<char> &) const;          \
  template void GasPhase<dim>::unpack_cell(StepPlugins::StepState<dim> &,     \
                                           const unsigned int,                \
                                           const char *);                     \
  template void GasPhase<dim>::after_repartition(                             \
    StepPlugins::StepState<dim> &);                                           \
  template void GasPhase<dim>::save_checkpoint(                               \
    const StepPlugins::StepState<dim> &,                                      \
    const std::string &) const;                                               \
  template void GasPhase<dim>::load_checkpoint(StepPlugins::StepState<dim> &, \
                                               const std::string &);
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace Multiphase
} // namespace dcmpm
