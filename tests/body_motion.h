#ifndef dcmpm_tests_body_motion_h
#define dcmpm_tests_body_motion_h
// The rigid-body part of one body's motion, from its particles (tests of
// colliding and contacting bodies).

#include <dcmpm/particles/particle_store.h>

#include <utility>

/// Mass-weighted centre and velocity of body @p b (this process's
/// particles).
template <int dim>
std::pair<dealii::Point<dim>, dealii::Tensor<1, dim>>
centre_and_velocity(const dcmpm::ParticleStore<dim> &particles,
                    const unsigned int               b)
{
  dealii::Point<dim>     x;
  dealii::Tensor<1, dim> u;
  double                 m = 0;
  for (unsigned int p = 0; p < particles.size(); ++p)
    if (particles.body[p] == b)
      {
        x += particles.mass[p] * particles.position[p];
        u += particles.mass[p] * particles.velocity[p];
        m += particles.mass[p];
      }
  return {x / m, u / m};
}

#endif
