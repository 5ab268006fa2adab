#include <dcmpm/base/exceptions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/multiphase/gas_phase.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <limits>
#include <sstream>

// What the gas phase reports: its grid output fields, history columns, step
// limit and energy scale; the coupled step is in gas_phase.cc.

namespace dcmpm
{
  namespace Multiphase
  {
    template <int dim>
    void
    GasPhase<dim>::fill_output(NodeFields<dim> &nodes) const
    {
      std::vector<double> &rho = nodes.template field<double>(density_field);
      std::vector<double> &P   = nodes.template field<double>(pressure_field);
      std::vector<Tensor<1, dim>> &u =
        nodes.template field<Tensor<1, dim>>(velocity_field);
      std::vector<double> &theta_g =
        nodes.template field<double>(gas_fraction_field);
      std::vector<double> &theta_s =
        nodes.template field<double>(solid_fraction_field);
      std::vector<double> &dp =
        nodes.template field<double>(pressure_change_field);
      for (unsigned int i = 0; i < gas_density.size() && i < rho.size(); ++i)
        {
          rho[i]     = gas_density[i];
          P[i]       = pressure(gas_material_density[i]);
          u[i]       = gas_velocity[i];
          theta_g[i] = gas_density[i] / gas_material_density[i];
          theta_s[i] = i < solid_fraction.size() ? solid_fraction[i] : 0.0;
          dp[i]      = delta_p[i];
        }
    }



    template <int dim>
    double
    GasPhase<dim>::time_step_limit(
      const StepPlugins::StepState<dim> &state) const
    {
      const unsigned int  n = state.grid.n_nodes();
      std::vector<double> rate(n, 0.0);
      const auto add = [&](const unsigned int i, const Tensor<1, dim> &area) {
        const double c = std::sqrt(gamma * pressure(gas_material_density[i]) /
                                   gas_material_density[i]);
        rate[i] += std::abs(gas_velocity[i] * area) + c * area.norm();
      };
      for (const auto &face : dual->faces())
        {
          add(face.first, face.area);
          add(face.second, face.area);
        }
      for (const auto &face : dual->boundary_faces())
        add(face.node, face.area);
      state.grid.sum_over_processes(rate.data(), 1);
      double limit = std::numeric_limits<double>::infinity();
      for (unsigned int i = 0; i < state.grid.n_owned_nodes(); ++i)
        if (rate[i] > 0)
          limit = std::min(limit, dual->volume(i) / rate[i]);
      return courant_number * Utilities::MPI::min(limit, state.communicator);
    }



    template <int dim>
    double
    GasPhase<dim>::energy_scale(const StepPlugins::StepState<dim> &state) const
    {
      double volume = 0;
      for (unsigned int i = 0; i < state.grid.n_owned_nodes(); ++i)
        volume += dual->volume(i);
      return initial_pressure * Utilities::MPI::sum(volume, state.communicator);
    }



    template <int dim>
    std::vector<std::string>
    GasPhase<dim>::history_columns() const
    {
      std::vector<std::string> columns = {"gas_mass"};
      const char              *axes    = "xyz";
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(std::string("gas_momentum_") + axes[d]);
      columns.insert(columns.end(),
                     {"gas_kinetic_energy",
                      "gas_pressure_min",
                      "gas_pressure_max",
                      "largest_pressure_change"});
      return columns;
    }



    template <int dim>
    std::vector<double>
    GasPhase<dim>::history_values(
      const StepPlugins::StepState<dim> &state) const
    {
      // Sums over the owned nodes, added over processes; [mass, momentum,
      // kinetic energy], then the extremes.
      std::vector<double> sums(dim + 2, 0.0);
      double              p_min = std::numeric_limits<double>::max(), p_max = 0,
             largest_change = 0;
      for (unsigned int i = 0; i < state.grid.n_owned_nodes(); ++i)
        {
          const double m = gas_density[i] * dual->volume(i);
          sums[0] += m;
          for (unsigned int d = 0; d < dim; ++d)
            sums[1 + d] += m * gas_velocity[i][d];
          sums[dim + 1] += 0.5 * m * gas_velocity[i].norm_square();
          const double P = pressure(gas_material_density[i]);
          p_min          = std::min(p_min, P);
          p_max          = std::max(p_max, P);
          largest_change = std::max(largest_change, std::abs(delta_p[i]));
        }
      std::vector<double> values(dim + 2);
      Utilities::MPI::sum(sums, state.communicator, values);
      values.push_back(Utilities::MPI::min(p_min, state.communicator));
      values.push_back(Utilities::MPI::max(p_max, state.communicator));
      values.push_back(Utilities::MPI::max(largest_change, state.communicator));
      return values;
    }



    // Only the members defined here: the class is instantiated in
    // gas_phase.cc.
#define DCMPM_INSTANTIATE(dim)                                              \
  template void   GasPhase<dim>::fill_output(NodeFields<dim> &) const;      \
  template double GasPhase<dim>::time_step_limit(                           \
    const StepPlugins::StepState<dim> &) const;                             \
  template double GasPhase<dim>::energy_scale(                              \
    const StepPlugins::StepState<dim> &) const;                             \
  template std::vector<std::string> GasPhase<dim>::history_columns() const; \
  template std::vector<double>      GasPhase<dim>::history_values(          \
    const StepPlugins::StepState<dim> &) const;
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace Multiphase
} // namespace dcmpm
