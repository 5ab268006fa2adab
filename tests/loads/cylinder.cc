// The thick-walled cylinder under internal pressure against Lame's and
// Hill's closed forms (prm/benchmarks/thick_walled_cylinder_2d.prm and
// thick_walled_cylinder_hill.prm, where the sources are named):
//  - plane strain on a quarter ring (a pressure on the curved mesh face,
//    slip on the mapped symmetry faces), elastic, at rest: at every
//    particle, u_r and sigma_tt from Lame's solution at its initial radius
//    within 2 % (the case's resolution gives about 0.05 %);
//  - the same cylinder run axisymmetric (one cell along the axis between
//    two slip faces: plane strain), elastic with nu = 0.3: the face load
//    is p 2 pi a h (1e-12) and u_r, sigma_tt within 2 %; loaded instead
//    by a particle traction on the innermost particles, the load is
//    p 2 pi r_p h (1e-12) and u_r within 2 %;
//  - J2 without hardening, p ramped up quasi-statically: the plastic
//    radius c (halfway between the outermost plastic and the innermost
//    elastic particle) within 3 % of Hill's c(p).
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  const double a = 0.1, b = 0.2;

  /// Lame's radial displacement and hoop stress at r for the pressure p.
  std::pair<double, double>
  lame(const double r, const double p, const double E, const double nu)
  {
    const double A = p * a * a / (b * b - a * a), B = A * b * b;
    return {(1 + nu) / E * ((1 - 2 * nu) * A * r + B / r), A + B / (r * r)};
  }

  std::vector<std::string>
  quiet(std::vector<std::string> settings)
  {
    for (const char *s : {"Output/Write particles=false",
                          "Output/Write grid=false",
                          "Output/Write particle table=false",
                          "Output/Progress=false"})
      settings.emplace_back(s);
    return settings;
  }

  /// Runs @p simulator to its end; returns the largest relative errors of
  /// u_r and sigma_tt against Lame's (p, E, nu) at the particles' initial
  /// radii.
  template <int dim>
  std::pair<double, double>
  lame_errors(Simulator<dim> &simulator,
              const double    p,
              const double    E,
              const double    nu,
              const bool      axisymmetric)
  {
    const ParticleStore<dim> &particles = simulator.get_particles();
    std::vector<Point<dim>>   start(particles.size());
    for (unsigned int i = 0; i < particles.size(); ++i)
      start[particles.id[i]] = particles.position[i];
    while (!simulator.finished())
      simulator.advance();
    double u_error = 0, hoop_error = 0;
    for (unsigned int i = 0; i < particles.size(); ++i)
      {
        const Point<dim> &x0 = start[particles.id[i]];
        const double      r =
          x0.norm_square() > 0 ? (axisymmetric ? x0[0] : x0.norm()) : 0;
        Tensor<1, dim> e_r;
        if (axisymmetric)
          e_r[0] = 1;
        else
          e_r = x0 / x0.norm();
        const double u = (particles.position[i] - x0) * e_r;
        double       hoop;
        if (axisymmetric)
          hoop = particles.hoop_stress[i];
        else
          {
            // sigma_tt = e_t . sigma e_t with e_t the hoop direction.
            Tensor<1, dim> e_t;
            e_t[0] = -e_r[1];
            e_t[1] = e_r[0];
            hoop   = e_t * (particles.stress[i] * e_t);
          }
        const auto [u_exact, hoop_exact] = lame(r, p, E, nu);
        u_error = std::max(u_error, std::abs(u - u_exact) / u_exact);
        hoop_error =
          std::max(hoop_error, std::abs(hoop - hoop_exact) / hoop_exact);
      }
    return {u_error, hoop_error};
  }



  void
  plane_strain()
  {
    Simulator<2> simulator(Parameters::read_file(
      SOURCE_DIR "/../../prm/benchmarks/thick_walled_cylinder_2d.prm",
      quiet({})));
    const auto [u_error, hoop_error] =
      lame_errors(simulator, 1e4, 1e8, 0, false);
    std::cout << "plane strain ring: largest error of u_r " << u_error
              << ", of sigma_tt " << hoop_error << std::endl;
    deallog << "plane strain: u_r and sigma_tt of Lame at every particle "
               "(2 %): "
            << yes_no(u_error < 0.02 && hoop_error < 0.02) << std::endl;
  }



  const std::string hill_file =
    SOURCE_DIR "/../../prm/benchmarks/thick_walled_cylinder_hill.prm";

  // The elastic cylinder, run axisymmetric, loaded on the mesh face or by
  // a particle traction on its innermost particles (@p on_particles).
  void
  axisymmetric(const bool on_particles)
  {
    const double             p = 72076, E = 1e8, nu = 0.3, h = 0.0025;
    std::vector<std::string> settings = {
      "Body 0/Material=linear elastic",
      "Boundary traction/Pressure=72076 * min(t / 0.005, 1)",
      "Simulation/End time=0.02",
      "Local damping/Damping coefficient=0.5"};
    if (on_particles)
      {
        settings.emplace_back("Boundary traction/Enabled=false");
        settings.emplace_back("Particle traction/Enabled=true");
        settings.emplace_back("Particle traction/Bodies=0");
        settings.emplace_back("Particle traction/Surface=0.1013 - x");
        settings.emplace_back(
          "Particle traction/Traction=72076 * min(t / 0.005, 1); 0");
      }
    Simulator<2> simulator(Parameters::read_file(hill_file, quiet(settings)));
    const auto [u_error, hoop_error] = lame_errors(simulator, p, E, nu, true);
    // The innermost particles sit at a + h / 4 (2 x 2 per cell).
    const double r_load = on_particles ? a + h / 4 : a;
    const double force  = simulator.history_value(
      on_particles ? "traction_force_x" : "boundary_force_x");
    const double expected = p * 2 * numbers::PI * r_load * h;
    std::cout << "axisymmetric cylinder, "
              << (on_particles ? "particle traction" : "face pressure")
              << ": load " << force << " N (p 2 pi r h = " << expected
              << "), largest error of u_r " << u_error << ", of sigma_tt "
              << hoop_error << std::endl;
    deallog << "axisymmetric, "
            << (on_particles ? "particle traction: the load p 2 pi r_p h" :
                               "face pressure: the load p 2 pi a h")
            << " (1e-12): "
            << yes_no(std::abs(force - expected) < 1e-12 * expected)
            << std::endl;
    // The particle load acts a quarter cell inside r = a, so its hoop
    // stress at the innermost particles is off by more than the face
    // load's; u_r is checked on both.
    if (on_particles)
      deallog << "u_r of Lame at every particle (2 %): "
              << yes_no(u_error < 0.02) << std::endl;
    else
      deallog << "u_r and sigma_tt of Lame at every particle (2 %): "
              << yes_no(u_error < 0.02 && hoop_error < 0.02) << std::endl;
  }



  void
  hill()
  {
    const double p = 72076, k = 1e5 / std::sqrt(3.);
    Simulator<2> simulator(Parameters::read_file(hill_file, quiet({})));
    const ParticleStore<2> &particles = simulator.get_particles();
    std::vector<double>     start(particles.size());
    for (unsigned int i = 0; i < particles.size(); ++i)
      start[particles.id[i]] = particles.position[i][0];
    while (!simulator.finished())
      simulator.advance();
    const std::vector<double> &eps_p =
      particles.field<double>(particles.field_index("plastic_strain"));
    double plastic = a, elastic = b;
    for (unsigned int i = 0; i < particles.size(); ++i)
      if (eps_p[i] > 0)
        plastic = std::max(plastic, start[particles.id[i]]);
      else
        elastic = std::min(elastic, start[particles.id[i]]);
    const double c = (plastic + elastic) / 2;
    // Hill's c(p): p = k (2 ln(c / a) + 1 - c^2 / b^2) grows with c;
    // bisection.
    double lo = a, hi = b;
    for (unsigned int i = 0; i < 60; ++i)
      {
        const double m = (lo + hi) / 2;
        (k * (2 * std::log(m / a) + 1 - m * m / (b * b)) > p ? hi : lo) = m;
      }
    const double c_hill = (lo + hi) / 2;
    std::cout << "Hill's cylinder: plastic radius " << c << " m (outermost "
              << "plastic particle " << plastic << ", innermost elastic "
              << elastic << "), Hill " << c_hill << " m, error "
              << (c - c_hill) / c_hill << std::endl;
    deallog << "J2: the plastic radius of Hill (3 %): "
            << yes_no(std::abs(c - c_hill) < 0.03 * c_hill) << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  plane_strain();
  axisymmetric(false);
  axisymmetric(true);
  hill();
}
