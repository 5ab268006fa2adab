#ifndef dcmpm_bodies_surface_region_h
#define dcmpm_bodies_surface_region_h

#include <deal.II/base/point.h>

#include <memory>
#include <string>

namespace dcmpm
{
  /**
   * `Region = surface`: the inside of a closed triangulated surface (STL,
   * OBJ, PLY, OFF, ... : any format the Assimp library reads), for a body
   * that fills it with particles as a box region does (the sub-cell
   * centres inside the surface). The file is read with Assimp, identical
   * vertices joined and polygons split into triangles; the surface must be
   * closed (no border edge), checked with CGAL, whose
   * Side_of_triangle_mesh (an AABB tree of the triangles) answers the
   * inside test.
   *
   * deal.II's own reader, GridIn<2, 3>::read_assimp(), is not used: in
   * deal.II 9.4 it accepts quadrilaterals only and stops on the triangles
   * of an STL file ("Incompatible mesh").
   */
  class SurfaceRegion
  {
  public:
    /**
     * Read @p filename; @p name (e.g. "Body 0") starts the one-line
     * InputError thrown for a file that cannot be read, holds no
     * triangle, or is not closed.
     */
    SurfaceRegion(const std::string &filename, const std::string &name);

    ~SurfaceRegion();

    /// Whether @p x lies inside the surface or on it.
    bool
    inside(const dealii::Point<3> &x) const;

    /// The volume the surface encloses.
    double
    volume() const;

    /// The number of triangles.
    unsigned int
    n_triangles() const;

  private:
    struct Implementation;
    std::unique_ptr<Implementation> implementation;
  };
} // namespace dcmpm

#endif
