// The bouncing ball in Siconos, as users of that platform would set it up: a
// LagrangianLinearTIDS for the gap (mass 1, dimensionless time in periods) with the
// forcing f(t) = -2 (1 + kappa sin 2 pi t), a fixed obstacle xi >= 0 through a
// LagrangianLinearTIR, NewtonImpactNSL(r), MoreauJeanOSI(theta = 1/2), TimeStepping
// with an LCP. Writes the impacts (steps with positive impulse after one without)
// as "tau,w", or with --summary one line of counts and the step rate.
//
// siconos_ball KAPPA R H T_END [--summary]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <siconos/kernel/SiconosKernel.hpp>

namespace {

double g_kappa = 0;

void forcing(double time, unsigned int, double* fext, unsigned int, double*) {
  fext[0] = -2.0 * (1.0 + g_kappa * std::sin(2.0 * M_PI * time));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: siconos_ball KAPPA R H T_END [--summary]\n");
    return 2;
  }
  g_kappa = std::atof(argv[1]);
  const double r = std::atof(argv[2]);
  const double h = std::atof(argv[3]);
  const double t_end = std::atof(argv[4]);
  const bool summary = argc > 5 && std::strcmp(argv[5], "--summary") == 0;

  SP::SiconosVector q0(new SiconosVector(1));
  SP::SiconosVector v0(new SiconosVector(1));
  (*q0)(0) = 0.0;
  (*v0)(0) = 0.0;
  SP::SiconosMatrix mass(new SimpleMatrix(1, 1));
  (*mass)(0, 0) = 1.0;
  SP::LagrangianLinearTIDS ball(new LagrangianLinearTIDS(q0, v0, mass));
  ball->setComputeFExtFunction(forcing);

  SP::SimpleMatrix c(new SimpleMatrix(1, 1));
  (*c)(0, 0) = 1.0;
  SP::NonSmoothLaw law(new NewtonImpactNSL(r));
  SP::Relation relation(new LagrangianLinearTIR(c));
  SP::Interaction contact(new Interaction(law, relation));

  SP::NonSmoothDynamicalSystem nsds(new NonSmoothDynamicalSystem(0.0, t_end));
  nsds->insertDynamicalSystem(ball);
  nsds->link(contact, ball);

  SP::MoreauJeanOSI osi(new MoreauJeanOSI(0.5));
  SP::TimeDiscretisation discretisation(new TimeDiscretisation(0.0, h));
  SP::OneStepNSProblem lcp(new LCP(SICONOS_LCP_LEMKE));
  SP::TimeStepping stepping(new TimeStepping(nsds, discretisation, osi, lcp));

  const auto steps = static_cast<long>(std::llround(t_end / h));
  SP::SiconosVector velocity = ball->velocity();
  SP::SiconosVector impulse = ball->p(1);
  long impacts = 0;
  bool previous_impulsive = false;
  const auto start = std::chrono::steady_clock::now();
  for (long k = 1; k <= steps; ++k) {
    stepping->computeOneStep();
    const bool impulsive = (*impulse)(0) > 0;
    if (impulsive && !previous_impulsive) {
      ++impacts;
      if (!summary) std::printf("%.17g,%.17g\n", stepping->nextTime(), (*velocity)(0));
    }
    previous_impulsive = impulsive;
    stepping->nextStep();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (summary)
    std::printf("steps=%ld impacts=%ld seconds=%.3f steps_per_second=%.4g\n", steps, impacts, seconds, steps / seconds);
  return 0;
}
