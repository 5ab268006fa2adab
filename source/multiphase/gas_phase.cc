#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/multiphase/advection.h>
#include <dcmpm/multiphase/gas_phase.h>
#include <dcmpm/multiphase/pressure_equilibrium.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/utilities.h>

#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dcmpm
{
  namespace Multiphase
  {
    namespace
    {
      // Give the nodes without solid the mass-weighted mean of their
      // neighbours' values, two layers deep: the fluxes of the continuity
      // step reach the faces between the first and the second empty node
      // beyond the solid (where advection brings solid in), and a face
      // carries the mean of its nodes' velocities, so both layers need the
      // solid's value for a translating body's faces to move with it.
      // On several processes each layer's values and weights go from the
      // owners (who have every neighbour) to the ghost copies before the
      // next layer reads them.
      template <int dim, typename T>
      void
      extend_to_empty_nodes(const BackgroundGrid<dim> &grid,
                            const std::vector<double> &mass,
                            std::vector<T>            &values)
      {
        const std::vector<unsigned int> &offsets = grid.adjacency_offsets;
        const std::vector<unsigned int> &indices = grid.adjacency_indices;
        constexpr unsigned int n_components      = sizeof(T) / sizeof(double);
        std::vector<double>    weight_of(mass);
        for (unsigned int layer = 0; layer < 2; ++layer)
          {
            grid.update_ghosts(reinterpret_cast<double *>(values.data()),
                               n_components);
            grid.update_ghosts(weight_of.data(), 1);
            const std::vector<T>      original = values;
            const std::vector<double> defined  = weight_of;
            for (unsigned int i = 0; i + 1 < offsets.size(); ++i)
              if (!(defined[i] > 0))
                {
                  T      sum{};
                  double weight = 0;
                  for (unsigned int k = offsets[i]; k < offsets[i + 1]; ++k)
                    {
                      const unsigned int j = indices[k];
                      if (defined[j] > 0)
                        {
                          sum += defined[j] * original[j];
                          weight += defined[j];
                        }
                    }
                  if (weight > 0)
                    {
                      values[i]    = sum / weight;
                      weight_of[i] = weight;
                    }
                }
          }
        grid.update_ghosts(reinterpret_cast<double *>(values.data()),
                           n_components);
      }

      // Throw InstabilityError with the first process's non-empty
      // @p message, on every process (a blow-up seen on one process must
      // not leave the others waiting in the next exchange).
      void
      throw_if_any(const std::string &message, const MPI_Comm communicator)
      {
        std::string first = message;
        if (Utilities::MPI::n_mpi_processes(communicator) > 1)
          for (const std::string &other :
               Utilities::MPI::all_gather(communicator, message))
            if (!other.empty())
              {
                first = other;
                break;
              }
        if (!first.empty())
          throw InstabilityError(first);
      }
    } // namespace



    template <int dim>
    GasPhase<dim>::GasPhase() = default;



    template <int dim>
    GasPhase<dim>::~GasPhase() = default;



    template <int dim>
    double
    GasPhase<dim>::pressure(const double rho0) const
    {
      return initial_pressure * std::pow(rho0 / initial_density, gamma);
    }



    template <int dim>
    void
    GasPhase<dim>::initialize(StepPlugins::StepState<dim> &state,
                              const bool                   resumed)
    {
      const Parameters &parameters = state.parameters;
      DCMPM_CHECK_INPUT(parameters.contact.model == ContactModel::none,
                        "Gas/Enabled: the gas phase with 'Contact/Model' "
                        "other than none is not built (all bodies form one "
                        "material-point phase).");
      DCMPM_CHECK_INPUT(parameters.algorithm.mass_matrix == "lumped",
                        "Gas/Enabled needs 'Mass matrix = lumped' (the "
                        "paper's section 6.1: the material-point phases use "
                        "the lumped mass).");
      DCMPM_CHECK_INPUT(!state.transfer.is_axisymmetric(),
                        "Gas/Enabled: the gas phase is planar only (no "
                        "axisymmetric control volumes yet).");
      DCMPM_CHECK_INPUT(state.constant_body_force != nullptr,
                        "Gas/Enabled needs a body force constant in space "
                        "and time (it acts on the gas too).");
      for (unsigned int b = 0; b < state.materials.size(); ++b)
        DCMPM_CHECK_INPUT(state.materials[b]->bulk_modulus() > 0,
                          "Gas/Enabled: the material model of Body "
                            << b
                            << " gives no bulk modulus for the pressure "
                               "equilibrium (eq. 45): its stress must follow "
                               "from the rate of deformation, so that it can "
                               "start at the gas's pressure (linear elastic, "
                               "or J2 plasticity with the linear equation of "
                               "state).");
      for (const auto &[id, type] : boundary_types)
        DCMPM_CHECK_INPUT(type != BoundaryType::inflow ||
                            inflow_velocity.norm() > 0,
                          "Gas/Boundary types: boundary "
                            << id
                            << " is an inflow but 'Inflow velocity' is 0.");

      const unsigned int n = state.grid.n_nodes();
      gas_density.assign(n, 0.0);
      gas_material_density.assign(n, initial_density);
      gas_velocity.assign(n, initial_velocity);
      set_up_mesh_data(state);
      if (density_function != nullptr || velocity_function != nullptr)
        set_initial_state(state);

      for (const auto &[id, type] : boundary_types)
        if (type == BoundaryType::inflow)
          {
            inflow_gas_density[id]          = inflow_density;
            inflow_gas_material_density[id] = inflow_density;
            inflow_solid[id]                = 0;
            inflow_fraction_sum[id]         = 1;
          }

      // The material points start in equilibrium with the gas (a resumed
      // run's particles have their stresses already).
      if (!resumed)
        for (unsigned int p = 0; p < state.particles.size(); ++p)
          {
            const double P =
              pressure_function == nullptr ?
                initial_pressure :
                pressure_function->value(state.particles.position[p]);
            for (unsigned int d = 0; d < dim; ++d)
              state.particles.stress[p][d][d] -= P;
          }

      using namespace NodeFieldFlags;
      NodeFields<dim> &nodes = state.nodes;
      density_field  = nodes.template declare_field<double>("gas_density",
                                                           output,
                                                           "gas_density");
      pressure_field = nodes.template declare_field<double>("gas_pressure",
                                                            output,
                                                            "gas_pressure");
      velocity_field =
        nodes.template declare_field<Tensor<1, dim>>("gas_velocity",
                                                     output,
                                                     "gas_velocity");
      gas_fraction_field =
        nodes.template declare_field<double>("gas_volume_fraction",
                                             output,
                                             "gas_volume_fraction");
      solid_fraction_field =
        nodes.template declare_field<double>("solid_volume_fraction",
                                             output,
                                             "solid_volume_fraction");
      pressure_change_field =
        nodes.template declare_field<double>("pressure_change",
                                             output,
                                             "pressure_change");
    }



    template <int dim>
    void
    GasPhase<dim>::set_initial_state(const StepPlugins::StepState<dim> &state)
    {
      const BackgroundGrid<dim> &grid = state.grid;
      // The first inadmissible value on this process; every process throws
      // together.
      std::string failure;
      const auto  fail = [&](const std::string &entry,
                            const std::string &text,
                            const double       value,
                            const Point<dim>  &x,
                            const char        *why) {
        if (failure.empty())
          {
            std::ostringstream message;
            message << "Gas/" << entry << " = '" << text << "' is " << value
                    << " at (" << x << "): " << why << ".";
            failure = message.str();
          }
      };
      // P / rho^gamma over the nodes, and the node of largest density
      // (the reference point of the isentrope: the same on any partition).
      double              k_min = std::numeric_limits<double>::max(), k_max = 0;
      std::vector<double> densest = {0, 0};
      Vector<double>      u(dim);
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        {
          const Point<dim> x = grid.node_position(i);
          if (density_function != nullptr)
            {
              const double rho = density_function->value(x);
              const double P   = pressure_function->value(x);
              if (!(std::isfinite(rho) && rho > 0))
                fail("Density", density_text, rho, x, "it must be positive");
              else if (!(std::isfinite(P) && P > 0))
                fail("Pressure", pressure_text, P, x, "it must be positive");
              else
                {
                  gas_material_density[i] = rho;
                  const double k          = P / std::pow(rho, gamma);
                  k_min                   = std::min(k_min, k);
                  k_max                   = std::max(k_max, k);
                  if (rho > densest[0])
                    densest = {rho, P};
                }
            }
          if (velocity_function != nullptr)
            {
              velocity_function->vector_value(x, u);
              for (unsigned int d = 0; d < dim; ++d)
                {
                  if (!std::isfinite(u[d]))
                    fail("Initial velocity",
                         velocity_text,
                         u[d],
                         x,
                         "it must be a finite number");
                  gas_velocity[i][d] = u[d];
                }
            }
        }
      if (Utilities::MPI::n_mpi_processes(state.communicator) > 1)
        for (const std::string &other :
             Utilities::MPI::all_gather(state.communicator, failure))
          if (!other.empty())
            {
              failure = other;
              break;
            }
      DCMPM_CHECK_INPUT(failure.empty(), failure);
      if (density_function == nullptr)
        return;

      k_min = Utilities::MPI::min(k_min, state.communicator);
      k_max = Utilities::MPI::max(k_max, state.communicator);
      DCMPM_CHECK_INPUT(k_max - k_min <= 1e-6 * k_max,
                        "Gas/Pressure and Gas/Density must lie on one "
                        "isentrope (the gas has no energy equation), but "
                        "Pressure / Density^gamma ranges from "
                          << k_min << " to " << k_max
                          << " over the nodes: write the pressure as P_ref * "
                             "(density / rho_ref)^gamma.");
      for (const std::vector<double> &other :
           Utilities::MPI::all_gather(state.communicator, densest))
        if (other[0] > densest[0])
          densest = other;
      initial_density  = densest[0];
      initial_pressure = densest[1];
    }



    template <int dim>
    void
    GasPhase<dim>::set_up_mesh_data(const StepPlugins::StepState<dim> &state)
    {
      dual                 = std::make_unique<DualMesh<dim>>(state.grid);
      const unsigned int n = state.grid.n_nodes();
      delta_p.assign(n, 0.0);
      correction.assign(n, 0.0);

      // Per node, over all processes (a node's boundary faces may belong
      // to cells of other processes): sum n n^T of its wall faces and
      // whether it has an inflow face.
      wall_normals.assign(n, SymmetricTensor<2, dim>());
      std::vector<double> inflow(n, 0.0);
      for (const auto &face : dual->boundary_faces())
        {
          const auto type = boundary_types.find(face.boundary_id);
          if (type == boundary_types.end() ||
              type->second == BoundaryType::wall)
            {
              const Tensor<1, dim> normal = face.area / face.area.norm();
              wall_normals[face.node] +=
                symmetrize(outer_product(normal, normal));
            }
          else if (type->second == BoundaryType::inflow)
            inflow[face.node] += face.area.norm();
        }
      state.grid.sum_over_processes(
        reinterpret_cast<double *>(wall_normals.data()),
        SymmetricTensor<2, dim>::n_independent_components);
      state.grid.sum_over_processes(inflow.data(), 1);
      inflow_node.assign(n, 0);
      for (unsigned int i = 0; i < n; ++i)
        inflow_node[i] = inflow[i] > 0;
    }



    template <int dim>
    void
    GasPhase<dim>::after_particles_to_grid(StepPlugins::StepState<dim> &state)
    {
      const BackgroundGrid<dim> &grid       = state.grid;
      const Transfer<dim>       &transfer   = state.transfer;
      ParticleStore<dim>        &particles  = state.particles;
      NodeFields<dim>           &nodes      = state.nodes;
      const unsigned int         n          = grid.n_nodes();
      const unsigned int         n_vertices = transfer.n_nodes_per_particle();

      // The solid's volume (eq. 14) and compliance sum_p m_p S_i / K_p.
      std::vector<double> compliance_of_body(state.materials.size());
      for (unsigned int b = 0; b < state.materials.size(); ++b)
        compliance_of_body[b] = 1.0 / state.materials[b]->bulk_modulus();
      solid_volume.assign(n, 0.0);
      solid_compliance.assign(n, 0.0);
      particle_volume.resize(particles.size());
      particle_pressure.resize(particles.size());
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const unsigned int *cell_nodes = transfer.particle_nodes(p);
          const double       *N          = transfer.shape_values(p);
          const double        m_over_K =
            particles.mass[p] * compliance_of_body[particles.body[p]];
          for (unsigned int v = 0; v < n_vertices; ++v)
            {
              solid_volume[cell_nodes[v]] += particles.volume[p] * N[v];
              solid_compliance[cell_nodes[v]] += m_over_K * N[v];
            }
        }
      grid.sum_over_processes(solid_volume.data(), 1);
      grid.sum_over_processes(solid_compliance.data(), 1);
      solid_fraction.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        solid_fraction[i] = solid_volume[i] / dual->volume(i);

      // The first call: the gas fills what the solid leaves.
      if (!fractions_set)
        for (unsigned int i = 0; i < n; ++i)
          gas_density[i] =
            std::max(0.0, 1 - solid_fraction[i]) * gas_material_density[i];
      fractions_set = true;

      // The P I part of s = sigma + P I (eq. 1): -sum_p v_p P(x_p) grad S_i,
      // with P the gas pressure interpolated to the particle.
      // P - P_0 is interpolated: exact for a uniform pressure, so that a
      // mixture at rest (sigma = -P_0 I) feels no force at all.
      std::vector<double> node_pressure(n);
      for (unsigned int i = 0; i < n; ++i)
        node_pressure[i] = pressure(gas_material_density[i]) - initial_pressure;
      // Added up over processes like the P2G sums (which the simulator
      // exchanged already).
      std::vector<Tensor<1, dim>> pressure_force(n);
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const unsigned int   *cell_nodes = transfer.particle_nodes(p);
          const double         *N          = transfer.shape_values(p);
          const Tensor<1, dim> *dN         = transfer.shape_gradients(p);
          double                dP         = 0;
          for (unsigned int v = 0; v < n_vertices; ++v)
            dP += N[v] * node_pressure[cell_nodes[v]];
          const double P       = initial_pressure + dP;
          particle_pressure[p] = P;
          particle_volume[p]   = particles.volume[p];
          for (unsigned int v = 0; v < n_vertices; ++v)
            pressure_force[cell_nodes[v]] -= particles.volume[p] * P * dN[v];
        }
      grid.sum_over_processes(reinterpret_cast<double *>(pressure_force.data()),
                              dim);
      for (unsigned int i = 0; i < n; ++i)
        nodes.internal_force[i] += pressure_force[i];
      fill_output(nodes);
    }



    template <int dim>
    void
    GasPhase<dim>::after_lagrangian_velocities(
      StepPlugins::StepState<dim> &state)
    {
      const BackgroundGrid<dim> &grid  = state.grid;
      NodeFields<dim>           &nodes = state.nodes;
      const unsigned int         n     = grid.n_nodes();
      const double               dt    = state.dt;

      // The solid at the nodes: rho_s = m / V, rho_s^0 = m / V_p (eq. 15),
      // the DC-weighted velocity of eq. 29; extended two nodes beyond the
      // solid (see extend_to_empty_nodes()).
      std::vector<double> rho_s(n), rho0_s(n, 0.0);
      for (unsigned int i = 0; i < n; ++i)
        {
          rho_s[i] = nodes.mass[i] / dual->volume(i);
          if (solid_volume[i] > 0)
            rho0_s[i] = nodes.mass[i] / solid_volume[i];
        }
      std::vector<Tensor<1, dim>> u_s(n);
      state.coefficients.weight_velocities(nodes.lagrangian_velocity, u_s);
      // (The owners weighted their nodes: extend_to_empty_nodes() sends
      // their values to the ghost copies before it reads them.)
      extend_to_empty_nodes(grid, nodes.mass, u_s);
      extend_to_empty_nodes(grid, nodes.mass, rho0_s);
      // The solid's bulk modulus at the nodes: m_i / sum_p m_p S_i / K_p.
      std::vector<double> K_s(n, 0.0);
      for (unsigned int i = 0; i < n; ++i)
        if (nodes.mass[i] > 0)
          K_s[i] = nodes.mass[i] / solid_compliance[i];
      extend_to_empty_nodes(grid, nodes.mass, K_s);

      // 6.1 for the gas: only the body force (its s is zero at P).
      std::vector<Tensor<1, dim>> u_g = gas_velocity;
      for (unsigned int i = 0; i < n; ++i)
        u_g[i] += dt * *state.constant_body_force;
      // The boundary conditions of the gas velocity: the inflow's, and no
      // normal component at walls (u less its part in the range of the
      // node's sum of n n^T over its wall faces).
      for (unsigned int i = 0; i < n; ++i)
        if (inflow_node[i])
          u_g[i] = inflow_velocity;
        else if (trace(wall_normals[i]) > 0)
          {
            if constexpr (dim == 1)
              u_g[i] = Tensor<1, dim>();
            else
              for (const auto &[value, vector] : eigenvectors(wall_normals[i]))
                if (value > 1e-12 * trace(wall_normals[i]))
                  u_g[i] -= (u_g[i] * vector) * vector;
          }

      // 6.2: eq. 42 for both phases, eq. 43 for the material densities.
      std::vector<double> div_rho_s, div_rho0_s, div_rho0_g;
      divergence(grid, *dual, rho_s, u_s, inflow_solid, div_rho_s);
      divergence(grid, *dual, rho0_s, u_s, {}, div_rho0_s);
      divergence(grid,
                 *dual,
                 gas_material_density,
                 u_g,
                 inflow_gas_material_density,
                 div_rho0_g);
      // The gas's mass fluxes, which carry its momentum too.
      std::vector<double>         mass_out(n, 0.0);
      std::vector<Tensor<1, dim>> momentum_out(n);
      for (const auto &face : dual->faces())
        {
          const Tensor<1, dim> u_f = 0.5 * (u_g[face.first] + u_g[face.second]);
          const double         flux  = u_f * face.area;
          const unsigned int   donor = flux >= 0 ? face.first : face.second;
          const double         F     = gas_density[donor] * flux;
          mass_out[face.first] += F;
          mass_out[face.second] -= F;
          momentum_out[face.first] += F * u_g[donor];
          momentum_out[face.second] -= F * u_g[donor];
        }
      // (the boundary faces' fluxes below, then the sum over processes)
      for (const auto &face : dual->boundary_faces())
        {
          const auto type = boundary_types.find(face.boundary_id);
          if (type == boundary_types.end() ||
              type->second == BoundaryType::wall)
            continue;
          const unsigned int i    = face.node;
          const double       flux = u_g[i] * face.area;
          if (flux < 0 && type->second == BoundaryType::inflow)
            {
              mass_out[i] += inflow_density * flux;
              momentum_out[i] += inflow_density * flux * inflow_velocity;
            }
          else
            {
              mass_out[i] += gas_density[i] * flux;
              momentum_out[i] += gas_density[i] * flux * u_g[i];
            }
        }
      grid.sum_over_processes(mass_out.data(), 1);
      grid.sum_over_processes(reinterpret_cast<double *>(momentum_out.data()),
                              dim);

      // The mixture velocity of eq. 46 and the advection term of eq. 45 on
      // the same faces: target = sum theta^n - dt (div(sum theta u_m) -
      // sum theta div u_m).
      std::vector<double>         theta_sum(n);
      std::vector<Tensor<1, dim>> u_m(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const double theta_g = gas_density[i] / gas_material_density[i];
          theta_sum[i]         = solid_fraction[i] + theta_g;
          u_m[i] =
            theta_sum[i] > 0 ?
              (solid_fraction[i] * u_s[i] + theta_g * u_g[i]) / theta_sum[i] :
              Tensor<1, dim>();
        }
      std::vector<double> div_theta, div_u_m;
      divergence(grid, *dual, theta_sum, u_m, inflow_fraction_sum, div_theta);
      velocity_divergence(grid, *dual, u_m, div_u_m);

      // The common pressure change per node (eq. 45).
      std::vector<double>      new_pressure(n), rho0_g_new(n), rho_g_new(n);
      std::vector<PhaseAtNode> phases;
      // The first failure on this process; every process throws together.
      std::string failure;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double V     = dual->volume(i);
          rho_g_new[i]       = gas_density[i] - dt * mass_out[i] / V;
          const double rho0g = gas_material_density[i] - dt * div_rho0_g[i];
          if (!(rho_g_new[i] >= 0 && rho0g > 0))
            {
              if (failure.empty())
                {
                  std::ostringstream message;
                  message << "The gas phase became unstable at ("
                          << grid.node_position(i) << ") at t = " << state.time
                          << ": its density would be " << rho_g_new[i]
                          << " and its material density " << rho0g
                          << ". Use a smaller time step.";
                  failure = message.str();
                }
              new_pressure[i] = pressure(gas_material_density[i]);
              rho0_g_new[i]   = gas_material_density[i];
              delta_p[i]      = 0;
              correction[i]   = 0;
              continue;
            }
          phases.clear();
          PhaseAtNode gas;
          gas.kind             = PhaseAtNode::Kind::gas;
          gas.density          = rho_g_new[i];
          gas.material_density = rho0g;
          gas.pressure         = pressure(rho0g);
          gas.modulus          = gamma;
          if (gas.density > 0)
            phases.push_back(gas);
          const double rho_s_new = rho_s[i] - dt * div_rho_s[i];
          if (rho_s_new > 0 && K_s[i] > 0)
            {
              PhaseAtNode solid;
              solid.kind             = PhaseAtNode::Kind::solid;
              solid.density          = rho_s_new;
              solid.material_density = rho0_s[i] - dt * div_rho0_s[i];
              solid.pressure         = gas.pressure;
              solid.modulus          = K_s[i];
              phases.push_back(solid);
            }
          const double target =
            theta_sum[i] - dt * (div_theta[i] - theta_sum[i] * div_u_m[i]);
          delta_p[i] = 0;
          if (!phases.empty() && target > 0)
            try
              {
                delta_p[i] = common_pressure_change(phases, target);
              }
            catch (const InstabilityError &error)
              {
                // No pressure change fills the target: typically the solid
                // left more of the node's volume in one step than its gas
                // can expand into.
                if (failure.empty())
                  {
                    std::ostringstream message;
                    message << "The phases' volumes at ("
                            << grid.node_position(i)
                            << ") at t = " << state.time
                            << " cannot be made to fill the node's control "
                               "volume (eq. 45: "
                            << error.what()
                            << "); the solid moved too far in one step for "
                               "the gas there. Use a smaller time step.";
                    failure = message.str();
                  }
              }
          new_pressure[i] = gas.pressure + delta_p[i];
          rho0_g_new[i]   = gas.material_density_at(delta_p[i]);
          // 6.4's correction of the solid's velocity gradient.
          correction[i] = (nodes.mass[i] > 0 && delta_p[i] != 0) ?
                            std::log1p(delta_p[i] / K_s[i]) / (dt * dim) :
                            0.0;
        }
      throw_if_any(failure, state.communicator);

      // The pressure gradient (Green-Gauss on the control volumes, in the
      // difference form: zero for a uniform pressure to round-off).
      std::vector<Tensor<1, dim>> grad_p(n);
      for (const auto &face : dual->faces())
        {
          const Tensor<1, dim> term =
            0.5 * (new_pressure[face.second] - new_pressure[face.first]) *
            face.area;
          grad_p[face.first] += term;
          grad_p[face.second] += term;
        }
      for (const auto &face : dual->boundary_faces())
        {
          const auto type = boundary_types.find(face.boundary_id);
          if (type != boundary_types.end() &&
              type->second == BoundaryType::pressure_outlet)
            grad_p[face.node] +=
              (outlet_pressure - new_pressure[face.node]) * face.area;
        }
      grid.sum_over_processes(reinterpret_cast<double *>(grad_p.data()), dim);

      // 6.2's pressure acceleration (eq. 47) and 6.3's drag (eq. 48). The
      // force density on phase k is -theta_k grad P / sum theta: with the
      // discrete sum theta (which is not forced to 1, as for eq. 46's
      // mixture velocity) the phases' pressure forces add up to -grad P,
      // so the total momentum changes only by the boundary pressures. The
      // gas's momentum is rho_g^n u_g V (the mass its velocity multiplies
      // in the update below), so its acceleration divides by rho_g^0n.
      double work = 0;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double         V        = dual->volume(i);
          const Tensor<1, dim> gradient = theta_sum[i] > 0 ?
                                            grad_p[i] / (V * theta_sum[i]) :
                                            Tensor<1, dim>();
          Tensor<1, dim>       u_gas =
            u_g[i] - dt / gas_material_density[i] * gradient;
          const double m_s = nodes.mass[i];
          if (m_s > 0)
            {
              const Tensor<1, dim> old_u = nodes.lagrangian_velocity[i];
              Tensor<1, dim>       u_sol = old_u - dt / rho0_s[i] * gradient;
              const double         M_g   = gas_density[i] * V;
              if (drag_coefficient > 0 && M_g > 0)
                {
                  const double         a = drag_coefficient * V * dt;
                  const Tensor<1, dim> w =
                    (u_gas - u_sol) / (1 + a / M_g + a / m_s);
                  u_sol += a / m_s * w;
                  u_gas -= a / M_g * w;
                }
              nodes.lagrangian_velocity[i] = u_sol;
              if (i < grid.n_owned_nodes())
                work +=
                  m_s * (u_sol - old_u) * 0.5 * (u_sol + nodes.velocity[i]);
            }
          u_g[i] = u_gas;
        }
      state.external_work += Utilities::MPI::sum(work, state.communicator);

      // The gas's new state: the density of eq. 42, the material density
      // after the pressure change, the momentum carried by the mass fluxes.
      for (unsigned int i = 0; i < n; ++i)
        {
          const double         V = dual->volume(i);
          const Tensor<1, dim> momentum =
            gas_density[i] * u_g[i] - dt / V * momentum_out[i];
          gas_density[i]          = rho_g_new[i];
          gas_material_density[i] = rho0_g_new[i];
          gas_velocity[i] = rho_g_new[i] > 0 ? momentum / rho_g_new[i] : u_g[i];
        }
      for (unsigned int i = 0; i < n; ++i)
        if (inflow_node[i])
          gas_velocity[i] = inflow_velocity;
      // Every process computed its nodes from the same sums; the owners'
      // values are the ones kept.
      grid.update_ghosts(gas_density.data(), 1);
      grid.update_ghosts(gas_material_density.data(), 1);
      grid.update_ghosts(reinterpret_cast<double *>(gas_velocity.data()), dim);
    }



    template <int dim>
    bool
    GasPhase<dim>::runs_without_particles() const
    {
      return true;
    }



    template <int dim>
    const std::vector<double> *
    GasPhase<dim>::volumetric_rate_correction() const
    {
      return &correction;
    }



    template <int dim>
    void
    GasPhase<dim>::after_stress_update(StepPlugins::StepState<dim> &state)
    {
      // The work of the P I part of s on the particles: -P dv.
      double work = 0;
      for (unsigned int p = 0; p < state.particles.size(); ++p)
        work -= particle_pressure[p] *
                (state.particles.volume[p] - particle_volume[p]);
      state.external_work += Utilities::MPI::sum(work, state.communicator);
    }



    template <int dim>
    void
    GasPhase<dim>::end_of_step(StepPlugins::StepState<dim> &state)
    {
      fill_output(state.nodes);
    }



    template class GasPhase<1>;
    template class GasPhase<2>;
    template class GasPhase<3>;
  } // namespace Multiphase
} // namespace dcmpm

DCMPM_REGISTER_STEP_PLUGIN(
  dcmpm::Multiphase::GasPhase,
  "Gas",
  "Run a gas phase on the mesh, coupled with the material points as in the "
  "paper's section 6 (doc/multiphase.md): volume fractions, the common "
  "pressure change of eq. 45, the pressure gradient, drag.")
