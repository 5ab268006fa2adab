// Two elastic disks colliding head-on along their line of centres
// (prm/contact_two_disks.prm: E = 1e5, v / c = 0.01, a 40 x 20 mesh), up to
// t = 1.2, with the three ways of handling two bodies on one mesh:
//  - penalty contact (the case file): the total momentum stays zero (1e-12
//    of one disk's momentum: the penalty forces at a node are equal and
//    opposite, and the DCA of each field keeps its field's total force);
//    the disks touch (their centres come closer than 0.4, the sum of the
//    radii: the penalty acts where the volumes overlap) but overlap by
//    less than half a cell; disk 0 leaves with the speed an elastic
//    collision of equal masses gives, 0.1, within 2 % (measured 0.994);
//    the contact never pulls (disk 0's momentum along the line of centres
//    never grows by 1e-12 of its initial value in a step); no energy is
//    created;
//  - the velocity correction: the same momentum and no-pull checks, and
//    the rebound within 10 % (measured 0.915): the correction is
//    perfectly plastic at the nodes it acts on, in every step of the
//    contact (doc/contact.md); it meets the disks at the nodes both reach,
//    up to two cells apart;
//  - with the other shape functions: the penalty with gimp (the checks
//    above hold, and disk 0 rebounds: measured -0.0995), the velocity
//    correction with gimp, cpdi and the quadratic and cubic B-splines
//    (momentum, no pull, no energy created, and disk 0 rebounds, u0 <
//    -0.05: measured -0.085, -0.075, -0.076, -0.058: the wider the
//    support, the more nodes both fields reach, and the correction is
//    perfectly plastic at each of them). The penalty with CPDI and the
//    B-splines is refused (measured: it creates 0.5 % and 6 % of the
//    energy with CPDI and the quadratic B-splines, and the cubic run
//    becomes unstable);
//  - one velocity field ('none'): the disks pull on each other across
//    their common nodes while they separate (disk 0's momentum along the
//    line grows by more than 0.1 % of its initial value in all).
// Measured numbers go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../body_motion.h"
#include "../tests.h"

using namespace dcmpm;

namespace
{
  struct Result
  {
    double       largest_momentum = 0;
    double       pull             = 0;
    double       largest_pull     = 0;
    double       closest          = 1;
    Tensor<1, 2> u0;
    double       energy_ratio      = 0;
    unsigned int max_contact_nodes = 0;
    double       disk_momentum     = 0;
  };

  Result
  run(const std::string &model,
      const std::string &normal,
      const std::string &functions = "linear")
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/contact_two_disks.prm",
                            {"Contact/Model=" + model,
                             "Contact/Normal contact=" + normal,
                             "Algorithm/Shape functions=" + functions,
                             "Output/Write particles=false",
                             "Output/Write grid=false"}));
    Result             r;
    const double       e0 = simulator.get_energies().total();
    const Tensor<1, 2> e({1, 0});
    double p_old = centre_and_velocity(simulator.get_particles(), 0).second *
                   e * 0.5 * simulator.get_energies().mass;
    r.disk_momentum = p_old;
    while (!simulator.finished())
      {
        simulator.advance();
        r.largest_momentum  = std::max(r.largest_momentum,
                                      simulator.get_energies().momentum.norm());
        const auto [x0, u0] = centre_and_velocity(simulator.get_particles(), 0);
        const auto [x1, u1] = centre_and_velocity(simulator.get_particles(), 1);
        (void)u1;
        r.closest      = std::min(r.closest, x0.distance(x1));
        const double p = u0 * e * 0.5 * simulator.get_energies().mass;
        r.pull += std::max(0.0, p - p_old);
        r.largest_pull = std::max(r.largest_pull, p - p_old);
        p_old          = p;
        r.u0           = u0;
        if (model != "none")
          r.max_contact_nodes =
            std::max(r.max_contact_nodes,
                     static_cast<unsigned int>(
                       simulator.history_value("n_contact_nodes")));
      }
    r.energy_ratio = simulator.get_energies().total() / e0;
    std::cout << model << ", " << normal << ", " << functions
              << ": largest |p| / disk momentum "
              << r.largest_momentum / r.disk_momentum << ", closest "
              << r.closest << ", final u0 " << r.u0 << ", pull / p0 "
              << r.pull / r.disk_momentum << ", largest step pull / p0 "
              << r.largest_pull / r.disk_momentum << ", energy ratio "
              << r.energy_ratio << ", most contact nodes "
              << r.max_contact_nodes << std::endl;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Tensor<1, 2> rebound = Tensor<1, 2>({-0.1, 0});
  const double       speed   = rebound.norm();
  const auto         common  = [&](const Result &r, const std::string &name) {
    deallog << name << ": total momentum stays zero (1e-12): "
            << yes_no(r.largest_momentum < 1e-12 * r.disk_momentum)
            << std::endl;
    deallog << name << ": never pulls (no step adds 1e-12 of p0): "
            << yes_no(r.largest_pull <= 1e-12 * r.disk_momentum) << std::endl;
    deallog << name << ": no energy is created (1e-6): "
            << yes_no(r.energy_ratio < 1 + 1e-6) << std::endl;
  };

  const Result p = run("frictionless", "penalty");
  common(p, "penalty");
  // h = 0.05: touching means centres closer than 0.4, overlapping by less
  // than h / 2.
  deallog << "penalty: the disks touch, overlapping by less than h / 2: "
          << yes_no(p.closest < 0.4 && p.closest > 0.4 - 0.025 &&
                    p.max_contact_nodes > 0)
          << std::endl;
  deallog << "penalty: disk 0 leaves at -0.1 within 2 %: "
          << yes_no((p.u0 - rebound).norm() < 0.02 * speed) << std::endl;

  const Result c = run("frictionless", "velocity correction");
  common(c, "velocity correction");
  // Fields meet at the nodes both reach: up to two cells (0.1) apart.
  deallog << "velocity correction: the disks meet (centres closer than 0.4 "
             "+ 2 h): "
          << yes_no(c.closest < 0.5 && c.max_contact_nodes > 0) << std::endl;
  deallog << "velocity correction: disk 0 leaves at -0.1 within 10 %: "
          << yes_no((c.u0 - rebound).norm() < 0.10 * speed) << std::endl;

  // The other shape functions: the penalty with GIMP (the B-splines and
  // CPDI are refused with it), the velocity correction with every one.
  const std::vector<std::pair<std::string, std::string>> combinations = {
    {"penalty", "gimp"},
    {"velocity correction", "gimp"},
    {"velocity correction", "cpdi"},
    {"velocity correction", "quadratic b-spline"},
    {"velocity correction", "cubic b-spline"}};
  for (const auto &[normal, functions] : combinations)
    {
      const Result r = run("frictionless", normal, functions);
      common(r, normal + ", " + functions);
      deallog << normal << ", " << functions << ": the disks touch, "
              << "disk 0 rebounds (u0 < -0.05): "
              << yes_no(r.closest < 0.5 && r.max_contact_nodes > 0 &&
                        r.u0[0] < -0.05)
              << std::endl;
    }

  const Result s = run("none", "velocity correction");
  deallog << "one field: the disks pull on each other (> 0.1 % of p0): "
          << yes_no(s.pull > 0.001 * s.disk_momentum) << std::endl;
}
