#ifndef dcmpm_material_stress_update_h
#define dcmpm_material_stress_update_h

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/node_fields.h>
#include <dcmpm/transfer/transfer.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <algorithm>

namespace dcmpm
{
  namespace Material
  {
    /// What a stress update reads: the step's grid state and size.
    template <int dim>
    struct StressUpdateData
    {
      const BackgroundGrid<dim> &grid;
      /// The shape functions at x_p^n cached for this step (and r_p^n).
      const Transfer<dim> &transfer;
      /// nodes.weighted_velocity: sum_i C_li u_i^L (eq. 29).
      const NodeFields<dim> &nodes;
      double                 dt;
      /// The (r, z) equations: the hoop strain rate u_r / r_p enters.
      bool axisymmetric;
      /// Every particle belongs to body 0: no test of the body per particle.
      bool single_body;
      /**
       * Null, or per node a rate b_i that is subtracted, interpolated to
       * the particle, from each diagonal entry of the velocity gradient: the
       * gas phase's pressure equilibrium (the paper's section 6.4: L - ln(
       * rho^0L / rho^0*) / dt I; see Multiphase::GasPhase).
       */
      const double *volumetric_rate_correction = nullptr;
    };

    /**
     * The loop of every model's max_signal_speed(): max_p (c_p + |u_p|)
     * over the particles p of @p body (0 if it has none), with the
     * particle's wave speed c_p = @p wave_speed(p); max_p c_p (for
     * max_wave_speed()) when @p with_velocity is false.
     */
    template <int dim, typename WaveSpeed>
    inline double
    max_signal_speed_of(const ParticleStore<dim> &particles,
                        const unsigned int        body,
                        const WaveSpeed          &wave_speed,
                        const bool                with_velocity = true)
    {
      double fastest = 0;
      for (unsigned int p = 0; p < particles.size(); ++p)
        if (particles.body[p] == body)
          fastest =
            std::max(fastest,
                     wave_speed(p) +
                       (with_velocity ? particles.velocity[p].norm() : 0.0));
      return fastest;
    }



    template <int dim, class Model>
    double
    ParticleWaveSpeeds<dim, Model>::max_signal_speed(
      const ParticleStore<dim> &particles,
      const unsigned int        body) const
    {
      const Model &model = static_cast<const Model &>(*this);
      return max_signal_speed_of(particles, body, [&](const unsigned int p) {
        return model.particle_wave_speed(particles, p);
      });
    }



    template <int dim, class Model>
    double
    ParticleWaveSpeeds<dim, Model>::max_wave_speed(
      const ParticleStore<dim> &particles,
      const unsigned int        body) const
    {
      const Model &model = static_cast<const Model &>(*this);
      return max_signal_speed_of(
        particles,
        body,
        [&](const unsigned int p) {
          return model.particle_wave_speed(particles, p);
        },
        false);
    }



    /**
     * The particle loop of every material model's update_stresses(),
     * compiled into the model's file with its update inlined (the loop runs
     * once per particle per step, a virtual call per particle would cost
     * more than the update itself).
     *
     * For each particle p of @p body: the velocity gradient
     * L_p = sum_l u_hat_l (x) grad S_l(x_p^n) from the DC-weighted
     * Lagrangian velocities (section 4.2, eqs. 28-29 with u^n replaced by
     * u^L) and, axisymmetric, the hoop rate u_hat_r / r_p^n; then
     * `update(p, L, hoop_rate)`, which advances the particle's stress and
     * returns the stress power density times dt; then the shared kinematics:
     * the strain energy (eq. 31), v_p *= det(I + dt L_p) (1 + dt u_r / r_p)
     * and F_p = (I + dt L_p) F_p. Returns the stress work added.
     */
    template <int dim, unsigned int n_fixed, typename ParticleUpdate>
    inline double
    for_each_particle_with(const StressUpdateData<dim> &data,
                           const unsigned int           body,
                           ParticleStore<dim>          &particles,
                           const ParticleUpdate        &update)
    {
      // The node count per particle, known at compile time for the common
      // shape functions (Transfer::with_node_count()).
      const unsigned int nodes_per_cell =
        n_fixed != 0 ? n_fixed : data.transfer.n_nodes_per_particle();
      // Plain pointers, so that the stores below need not make the compiler
      // reload the arrays' addresses through the store's references.
      const Tensor<1, dim> *const u_hat   = data.nodes.weighted_velocity.data();
      const unsigned int *const   body_of = particles.body.data();
      const auto                  nodes_of = data.transfer.node_lists();
      double *const               volume   = particles.volume.data();
      double *const         strain_energy  = particles.strain_energy.data();
      Tensor<2, dim> *const F           = particles.deformation_gradient.data();
      const unsigned int    n_particles = particles.size();
      const double          dt          = data.dt;
      const double *const   correction  = data.volumetric_rate_correction;
      double                added_energy = 0;
      for (unsigned int p = 0; p < n_particles; ++p)
        {
          if (!data.single_body && body_of[p] != body)
            continue;
          const unsigned int   *cell_nodes = nodes_of(p);
          const Tensor<1, dim> *dN         = data.transfer.shape_gradients(p);
          // On the components (as in Transfer's loops: fewer instructions
          // than GCC makes of the Tensor expressions).
          Tensor<2, dim> L;
          for (unsigned int v = 0; v < nodes_per_cell; ++v)
            {
              const Tensor<1, dim> &u = u_hat[cell_nodes[v]];
              for (unsigned int c = 0; c < dim; ++c)
                for (unsigned int d = 0; d < dim; ++d)
                  L[c][d] += u[c] * dN[v][d];
            }

          if (correction != nullptr)
            {
              const double *N = data.transfer.shape_values(p);
              double        b = 0;
              for (unsigned int v = 0; v < nodes_per_cell; ++v)
                b += N[v] * correction[cell_nodes[v]];
              for (unsigned int d = 0; d < dim; ++d)
                L[d][d] -= b;
            }

          // The hoop strain rate u_r / r_p of an axisymmetric run, from the
          // same weighted velocities as L.
          double hoop_rate = 0;
          if (data.axisymmetric)
            {
              const double *N        = data.transfer.shape_values(p);
              double        u_radial = 0;
              for (unsigned int v = 0; v < nodes_per_cell; ++v)
                u_radial += N[v] * u_hat[cell_nodes[v]][0];
              hoop_rate = u_radial / data.transfer.radius(p);
            }
          const double energy = volume[p] * update(p, L, hoop_rate);
          strain_energy[p] += energy;
          added_energy += energy;

          Tensor<2, dim> increment;
          for (unsigned int c = 0; c < dim; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              increment[c][d] = (c == d ? 1.0 : 0.0) + dt * L[c][d];
          const double volume_ratio =
            determinant(increment) * (1 + dt * hoop_rate);
          volume[p] *= volume_ratio;
          const Tensor<2, dim> old_F = F[p];
          for (unsigned int c = 0; c < dim; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              {
                double sum = 0;
                for (unsigned int e = 0; e < dim; ++e)
                  sum += increment[c][e] * old_F[e][d];
                F[p][c][d] = sum;
              }
        }
      return added_energy;
    }



    /// See for_each_particle_with(): the loop compiled for the run's node
    /// count per particle.
    template <int dim, typename ParticleUpdate>
    inline double
    for_each_particle(const StressUpdateData<dim> &data,
                      const unsigned int           body,
                      ParticleStore<dim>          &particles,
                      const ParticleUpdate        &update)
    {
      return data.transfer.with_node_count([&](auto n) {
        return for_each_particle_with<dim, decltype(n)::value>(data,
                                                               body,
                                                               particles,
                                                               update);
      });
    }
  } // namespace Material
} // namespace dcmpm

#endif
