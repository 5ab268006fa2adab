#include <dcmpm/base/exceptions.h>
#include <dcmpm/bodies/surface_region.h>

#include <cmath>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace dcmpm
{
  using Kernel    = CGAL::Exact_predicates_inexact_constructions_kernel;
  using CGALPoint = Kernel::Point_3;
  using Mesh      = CGAL::Surface_mesh<CGALPoint>;

  struct SurfaceRegion::Implementation
  {
    Mesh                                                       mesh;
    std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
    double                                                     volume = 0;
  };



  SurfaceRegion::SurfaceRegion(const std::string &filename,
                               const std::string &name)
    : implementation(std::make_unique<Implementation>())
  {
    Assimp::Importer importer;
    // STL stores each triangle with its own vertices: join the identical
    // ones, so that neighbouring triangles share them.
    const aiScene *scene = importer.ReadFile(filename,
                                             aiProcess_JoinIdenticalVertices |
                                               aiProcess_Triangulate);
    DCMPM_CHECK_INPUT(scene != nullptr,
                      name << ": cannot read the surface file <" << filename
                           << ">: " << importer.GetErrorString());
    Mesh &mesh = implementation->mesh;
    for (unsigned int m = 0; m < scene->mNumMeshes; ++m)
      {
        const aiMesh                   *part = scene->mMeshes[m];
        std::vector<Mesh::Vertex_index> vertices;
        for (unsigned int v = 0; v < part->mNumVertices; ++v)
          vertices.push_back(mesh.add_vertex(CGALPoint(part->mVertices[v].x,
                                                       part->mVertices[v].y,
                                                       part->mVertices[v].z)));
        for (unsigned int f = 0; f < part->mNumFaces; ++f)
          if (part->mFaces[f].mNumIndices == 3)
            {
              const unsigned int *index = part->mFaces[f].mIndices;
              const auto          face  = mesh.add_face(vertices[index[0]],
                                              vertices[index[1]],
                                              vertices[index[2]]);
              DCMPM_CHECK_INPUT(face != Mesh::null_face(),
                                name << ": the surface <" << filename
                                     << "> is not a manifold (triangle " << f
                                     << " of mesh " << m
                                     << " cannot be joined to its "
                                        "neighbours: an edge with more than "
                                        "two triangles, or a flipped one).");
            }
      }
    DCMPM_CHECK_INPUT(mesh.number_of_faces() > 0,
                      name << ": the surface file <" << filename
                           << "> holds no triangle.");
    unsigned int n_border = 0;
    for (const auto halfedge : mesh.halfedges())
      n_border += mesh.is_border(halfedge);
    DCMPM_CHECK_INPUT(n_border == 0,
                      name << ": the surface <" << filename
                           << "> is not closed (" << n_border
                           << " border edges): 'Region = surface' fills the "
                              "inside of a closed surface.");
    implementation->volume =
      std::abs(CGAL::Polygon_mesh_processing::volume(mesh));
    implementation->side =
      std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(mesh);
  }



  SurfaceRegion::~SurfaceRegion() = default;



  bool
  SurfaceRegion::inside(const dealii::Point<3> &x) const
  {
    return (*implementation->side)(CGALPoint(x[0], x[1], x[2])) !=
           CGAL::ON_UNBOUNDED_SIDE;
  }



  double
  SurfaceRegion::volume() const
  {
    return implementation->volume;
  }



  unsigned int
  SurfaceRegion::n_triangles() const
  {
    return implementation->mesh.number_of_faces();
  }
} // namespace dcmpm
