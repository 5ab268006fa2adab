#ifndef dcmpm_output_particle_vtu_h
#define dcmpm_output_particle_vtu_h

#include <ostream>
#include <string>
#include <vector>

namespace dcmpm
{
  template <int dim>
  class ParticleStore;

  /**
   * The particle files for ParaView, written by dcmpm itself rather than by
   * DataOutBase (which writes every array as Float32): a VTK XML
   * UnstructuredGrid of vertex cells with the positions and every field
   * flagged FieldFlags::vtu in double precision (Float64) and the index
   * fields (id, body) as Int64, so that ids are exact beyond 2^24 and
   * masses keep all 16 digits. Vectors are padded to 3 components and
   * rank-2 tensors to 3x3, as ParaView expects. Inline base64 ("binary")
   * with 64-bit headers.
   */
  namespace ParticleVtu
  {
    /// Write the particles of this process as one .vtu file.
    template <int dim>
    void
    write(std::ostream &out, const ParticleStore<dim> &particles);

    /**
     * Write the .pvtu record that joins the process files @p pieces; the
     * arrays are described from @p particles (the same fields on every
     * process).
     */
    template <int dim>
    void
    write_record(std::ostream                   &out,
                 const std::vector<std::string> &pieces,
                 const ParticleStore<dim>       &particles);
  } // namespace ParticleVtu
} // namespace dcmpm

#endif
