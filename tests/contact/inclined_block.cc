// A block on a rigid plane inclined at 30 degrees under gravity
// (prm/contact_inclined_block.prm, set in the plane's frame: the plane is
// horizontal and gravity 30 degrees off its normal). Coulomb friction
// gives the acceleration along the plane a = g (sin 30 - mu cos 30):
//  - mu = 0.3: a = 2.357 within 2 % (a least-squares line through the
//    block's mean velocity for t in [0.1, 0.5], after the block has
//    settled on the plane);
//  - mu = 0.7 > tan 30: the block stays at rest (its mean velocity along
//    the plane below 1 % of g sin 30 times the run's 0.5);
//  - frictionless: a = g sin 30 = 4.905 within 2 %;
//  - the block does not sink into the plane (its lowest particle stays
//    above the plane minus a tenth of a cell).
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  struct Result
  {
    double acceleration = 0, final_velocity = 0, lowest = 1;
  };

  Result
  run(const std::string &model, const std::string &mu)
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/contact_inclined_block.prm",
                            {"Contact/Model=" + model,
                             "Contact/Friction coefficient=" + mu,
                             "Output/Write particles=false",
                             "Output/Write grid=false"}));
    // Least squares of the block's mean velocity u(t) = u0 + a t.
    double      n = 0, st = 0, su = 0, stt = 0, stu = 0;
    Result      r;
    const auto &particles = simulator.get_particles();
    while (!simulator.finished())
      {
        simulator.advance();
        double m = 0, momentum = 0;
        for (unsigned int p = 0; p < particles.size(); ++p)
          if (particles.body[p] == 0)
            {
              m += particles.mass[p];
              momentum += particles.mass[p] * particles.velocity[p][0];
              r.lowest = std::min(r.lowest, particles.position[p][1]);
            }
        const double t = simulator.get_time(), u = momentum / m;
        r.final_velocity = u;
        if (t >= 0.1)
          {
            n += 1;
            st += t;
            su += u;
            stt += t * t;
            stu += t * u;
          }
      }
    r.acceleration = (n * stu - st * su) / (n * stt - st * st);
    std::cout << model << " mu = " << mu << ": a = " << r.acceleration
              << ", final velocity " << r.final_velocity << ", lowest particle "
              << r.lowest << std::endl;
    return r;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const double g = 9.81, s = 0.5, c = std::sqrt(3.0) / 2;
  const double h = 0.05, plane = 0.2;

  const Result sliding = run("friction", "0.3");
  deallog << "mu = 0.3: a = g (sin 30 - mu cos 30) within 2 %: "
          << yes_no(std::abs(sliding.acceleration / (g * (s - 0.3 * c)) - 1) <
                    0.02)
          << std::endl;
  const Result resting = run("friction", "0.7");
  deallog << "mu = 0.7: the block stays at rest: "
          << yes_no(std::abs(resting.final_velocity) < 0.01 * g * s * 0.5)
          << std::endl;
  const Result free = run("frictionless", "0");
  deallog << "frictionless: a = g sin 30 within 2 %: "
          << yes_no(std::abs(free.acceleration / (g * s) - 1) < 0.02)
          << std::endl;
  deallog << "the block does not sink into the plane: "
          << yes_no(std::min({sliding.lowest, resting.lowest, free.lowest}) >
                    plane - 0.1 * h)
          << std::endl;
}
