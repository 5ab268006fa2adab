#ifndef dcmpm_contact_penalty_h
#define dcmpm_contact_penalty_h

#include <dcmpm/contact/velocity_correction.h>

#include <vector>

namespace dcmpm
{
  namespace FieldInteraction
  {
    /**
     * The penalty law (`Contact/Normal contact = penalty`,
     * doc/contact.md): at every node where two fields k, j have mass and
     * their volumes overlap, o_i = (V_ik + V_ij) / V_i - 1 > 0 (V_ik =
     * sum_p v_p S_i(x_p) over field k, V_i = int S_i), the pressure
     * p_i = K o_i acts on the contact area A_i of the node: f_ik -= p_i A_i
     * n_k, f_ij += p_i A_i n_k, added to the internal forces before the DCA
     * of each field (which then distributes them like the stress forces).
     * K = 'Penalty factor' times the larger rho c^2 of the two fields; n_k
     * as in the velocity correction; A_i from the fields' volume gradients.
     * The work of these forces is (nearly) the change of the energy
     * sum_i V_i K o_i^2 / 2, so the contact is elastic. Friction (limited
     * by mu times the normal impulse of the step) and the triple junctions
     * are the velocity correction's.
     */
    template <int dim>
    class Penalty : public VelocityCorrection<dim>
    {
    public:
      void
      initialize(const Parameters    &parameters,
                 VelocityFields<dim> &fields,
                 NodeFields<dim>     &total) override;

      /// The modulus rho c^2 needs the bodies' wave speeds.
      bool
      needs_wave_speeds() const override;

      /// Also the fields' moduli and the node volumes V_i (the fields'
      /// volumes sum_p v_p S_i(x_p) are summed in the base's pass).
      void
      add_particle_sums(VelocityFields<dim>              &fields,
                        const BackgroundGrid<dim>        &grid,
                        const Transfer<dim>              &transfer,
                        const ParticleStore<dim>         &particles,
                        const std::vector<double>        &wave_speed,
                        const std::vector<unsigned char> &constrained) override;

      /// The penalty forces (above), and the energy sum_i V_i K o_i^2 / 2
      /// at the overlaps (history's contact_energy).
      void
      add_forces(VelocityFields<dim> &fields) override;

    private:
      /// 'Penalty factor'.
      double penalty_factor = 0;
      bool   axisymmetric   = false;
      /// Initial density per body (the modulus rho c^2).
      std::vector<double> body_density;
      /// Per field: the largest rho c^2 of its bodies this step.
      std::vector<double> field_modulus;
      /// V_i = int S_i (2 pi r S_i axisymmetric), locally relevant nodes.
      std::vector<double> node_volume;
    };
  } // namespace FieldInteraction
} // namespace dcmpm

#endif
