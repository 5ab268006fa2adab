// CB-Geo's hydrostatic column (prm/benchmarks/hydrostatic_column_2d.prm:
// 0.2 x 0.1 m, E = 1 MPa, nu = 0, rho = 1800, gravity, Cundall's damping
// to rest, cells of 0.01 m) with each of 'Algorithm/Shape functions', the
// particles against the closed form at rest: settlement rho g (H y - y^2 /
// 2) / E, stress sigma_yy = -rho g (H - y_p) at the particle.
//  - every function: the settlement of every particle within 0.5 % of the
//    top's rho g H^2 / 2E;
//  - linear: the stress is constant per cell (Q1: constant strain), the
//    cell centre's value (1 % of rho g H), so the particles, a quarter cell
//    off the centre, are off the closed form by rho g h / 4 (2.5 % of
//    rho g H);
//  - gimp: the 2 x 2 particles' domains tile the cells, so GIMP's averaged
//    weights are the cell's Q1 functions wherever no domain straddles a
//    face; the settlement moves the domains across the faces by at most
//    1 % of a cell: the staircase stays (2 % to 3 % of rho g H), the
//    stresses within 0.5 % of rho g H of linear's;
//  - cpdi: the same tiling domains, barely deformed: GIMP's weights but
//    for CPDI's interpolation of the hat functions through the domain's
//    corners, so the staircase stays too, within 0.5 % of rho g H of
//    GIMP's stresses;
//  - quadratic b-spline: C^1 functions, a stress field without the
//    staircase: within 0.5 % of rho g H at every particle more than a cell
//    from the base and from the free surface; the top cell's particles,
//    whose nodes' supports see material on one side only, within 2 %; with
//    4 x 4 particles per cell within 0.75 % everywhere and 0.5 % away from
//    the base and the surface;
//  - cubic b-spline: 2 x 2 particles under-integrate its 4 x 4 supports
//    (an oscillation from the base, measured 4.2 % of rho g H); with 4 x 4
//    per cell it falls to below 2 %.
// Measured values go to stdout.

#include "../hydrostatic_column.h"

#include <algorithm>
#include <iostream>
#include <string>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  hydrostatic_column::Errors
  column(const std::string &functions, const unsigned int per_cell = 2)
  {
    const hydrostatic_column::Errors e = hydrostatic_column::run(
      {"Algorithm/Shape functions=" + functions,
       "Body 0/Particles per cell per direction=" + std::to_string(per_cell)});
    std::cout << functions << ", " << per_cell << " x " << per_cell
              << " particles per cell: settlement error " << e.settlement
              << " of rho g H^2 / 2E; stress error " << e.stress
              << " of rho g H (" << e.interior_stress
              << " more than a cell from base and surface, "
              << e.top_cell_stress << " in the top cell)" << std::endl;
    return e;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const hydrostatic_column::Errors linear = column("linear"),
                                   gimp = column("gimp"), cpdi = column("cpdi"),
                                   quadratic = column("quadratic b-spline"),
                                   quadratic_4 =
                                     column("quadratic b-spline", 4),
                                   cubic   = column("cubic b-spline"),
                                   cubic_4 = column("cubic b-spline", 4);
  deallog << "settlement within 0.5 % of rho g H^2 / 2E with every function: "
          << yes_no(std::max({linear.settlement,
                              gimp.settlement,
                              cpdi.settlement,
                              quadratic.settlement,
                              quadratic_4.settlement,
                              cubic.settlement,
                              cubic_4.settlement}) < 0.005)
          << std::endl;
  deallog << "linear: the staircase, a quarter cell's rho g h / 4 off at the "
             "particles (2 % to 3 % of rho g H): "
          << yes_no(linear.stress > 0.02 && linear.stress < 0.03) << std::endl;
  double difference = 0;
  for (unsigned int k = 0; k < linear.stress_by_id.size(); ++k)
    difference =
      std::max(difference,
               std::abs(linear.stress_by_id[k] - gimp.stress_by_id[k]));
  std::cout << "gimp against linear: " << difference << " of rho g H"
            << std::endl;
  deallog << "gimp: the staircase too (2 % to 3 % of rho g H), within 0.5 % "
             "of rho g H of linear's stresses: "
          << yes_no(gimp.stress > 0.02 && gimp.stress < 0.03 &&
                    difference < 0.005)
          << std::endl;
  double cpdi_difference = 0;
  for (unsigned int k = 0; k < linear.stress_by_id.size(); ++k)
    cpdi_difference =
      std::max(cpdi_difference,
               std::abs(gimp.stress_by_id[k] - cpdi.stress_by_id[k]));
  std::cout << "cpdi against gimp: " << cpdi_difference << " of rho g H"
            << std::endl;
  deallog << "cpdi: the staircase too (2 % to 3 % of rho g H), within 0.5 % "
             "of rho g H of gimp's stresses: "
          << yes_no(cpdi.stress > 0.02 && cpdi.stress < 0.03 &&
                    cpdi_difference < 0.005)
          << std::endl;
  deallog << "quadratic b-spline: within 0.5 % of rho g H away from base and "
             "surface, 2 % in the top cell: "
          << yes_no(quadratic.interior_stress < 0.005 &&
                    quadratic.stress < 0.02)
          << std::endl;
  deallog << "quadratic b-spline, 4 x 4 per cell: within 0.75 % everywhere, "
             "0.5 % away from base and surface: "
          << yes_no(quadratic_4.stress < 0.0075 &&
                    quadratic_4.interior_stress < 0.005)
          << std::endl;
  deallog << "cubic b-spline: under-integrated with 2 x 2 (above 2 %), below "
             "2 % with 4 x 4 per cell: "
          << yes_no(cubic.stress > 0.02 && cubic_4.stress < 0.02) << std::endl;
}
