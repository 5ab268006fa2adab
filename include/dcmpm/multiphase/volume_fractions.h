#ifndef dcmpm_multiphase_volume_fractions_h
#define dcmpm_multiphase_volume_fractions_h

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/dual_mesh.h>
#include <dcmpm/particles/particle_store.h>

#include <vector>

namespace dcmpm
{
  namespace Multiphase
  {
    /// A material-point phase's quantities at the nodes.
    struct PhaseFractions
    {
      /// theta_i = V_pi / V_i (the paper's eq. 16).
      std::vector<double> volume_fraction;
      /// rho_i = m_i / V_i, the macroscopic density.
      std::vector<double> density;
      /// rho_i^0 = m_i / V_pi (eq. 15); 0 where the phase has no volume.
      std::vector<double> material_density;
    };

    /**
     * The node quantities of the material-point phase made of the bodies
     * flagged in @p in_phase (by body index), from its particles: the
     * lumped mass m_i = sum_p m_p S_i(x_p) (eq. 13's mass), the volume
     * V_pi = sum_p v_p S_i(x_p) (eq. 14), and from them theta_i, rho_i and
     * rho_i^0 with the control volumes V_i of @p dual. Sums over the locally
     * owned particles, added over processes (values on every local node).
     * The particles' cells and reference positions must be current.
     */
    template <int dim>
    PhaseFractions
    phase_fractions(const BackgroundGrid<dim> &grid,
                    const DualMesh<dim>       &dual,
                    const ParticleStore<dim>  &particles,
                    const std::vector<bool>   &in_phase);
  } // namespace Multiphase
} // namespace dcmpm

#endif
