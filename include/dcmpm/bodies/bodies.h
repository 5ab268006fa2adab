#ifndef dcmpm_bodies_bodies_h
#define dcmpm_bodies_bodies_h

#include <dcmpm/base/parameters.h>

#include <vector>

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;

  /**
   * Fill the regions of the "Body n" subsections with particles. A box,
   * sphere, annulus or expression region places one particle at the centre
   * of each of the n^dim sub-cells of every cell whose centre lies inside;
   * its region volume is the sub-cell's (the cell map's Jacobian times the
   * sub-cell's reference volume), its material volume that times the volume
   * fraction, its mass that times the density. A file region reads the
   * positions. A body that yields no particle, or a file position outside
   * the mesh, is an InputError.
   */
  template <int dim>
  void
  create_particles(const Parameters          &parameters,
                   const BackgroundGrid<dim> &grid,
                   ParticleStore<dim>        &particles);

} // namespace dcmpm

#endif
