#pragma once
// Moreau's time-stepping scheme (reference [2] of the paper) for the ball, in the
// form Siconos' MoreauJeanOSI with theta = 1/2 computes it, in the dimensionless
// relative coordinates: gap xi, relative velocity w, forcing
// f(t) = -2 (1 + kappa sin 2 pi t) (time t in excitation periods). One step of size h:
//   w_free = w_k + h (f(t_k) + f(t_k+1)) / 2,
//   contact active when the predicted gap xi_k + (h/2) w_k <= 0,
//   w_k+1 = max(w_free, -r w_k) if active (the one-contact LCP in closed form), else w_free,
//   xi_k+1 = xi_k + (h/2) (w_k + w_k+1).
// The impulse of the step is w_k+1 - w_free >= 0. An impact is a step with a
// positive impulse after a step without; consecutive steps with positive impulse
// form a contact phase (the scheme's version of chattering and sticking).
#include <cmath>
#include <cstdint>

#include "chatter/model/parameters.hpp"
#include "chatter/real.hpp"

namespace chatter {

template <real_number Real>
struct moreau_state {
  std::int64_t k = 0;  // step index: t = t0 + k h
  Real gap;            // xi
  Real velocity;       // w
  Real impulse{};      // of the step that led here
};

template <real_number Real>
class moreau_scheme {
 public:
  // Throws chatter::error unless h > 0 is finite.
  moreau_scheme(const parameters<Real>& p, Real h, Real t0 = Real(0)) : p_(p), h_(std::move(h)), t0_(std::move(t0)) {
    if (!is_finite(h_) || !(h_ > Real(0))) throw error("h must be finite and > 0");
    using std::cos;
    using std::sin;
    cos_step_ = cos(two_pi<Real>() * h_);
    sin_step_ = sin(two_pi<Real>() * h_);
  }

  const Real& h() const { return h_; }
  Real time(std::int64_t k) const { return t0_ + Real(k) * h_; }

  // f(t_k) = -2 (1 + kappa sin 2 pi t_k), exactly.
  Real forcing(std::int64_t k) const {
    using std::sin;
    return -2 * (Real(1) + p_.kappa() * sin(two_pi<Real>() * time(k)));
  }

  // Runs `steps` steps from s, calling observer(state) after each. The sine of the
  // phase advances by rotation (a few flops instead of a sin per step) and is
  // recomputed exactly every 64 steps, so its error stays below 100 ulps.
  template <class Observer>
  moreau_state<Real> run(moreau_state<Real> s, std::int64_t steps, Observer&& observer) const {
    using std::cos;
    using std::sin;
    const Real& kappa = p_.kappa();
    const Real& r = p_.r();
    const Real half_h = h_ / 2;
    Real sin_k(0);
    Real cos_k(0);
    auto resync = [&](std::int64_t k) {
      const Real phase = two_pi<Real>() * time(k);
      sin_k = sin(phase);
      cos_k = cos(phase);
    };
    resync(s.k);
    for (std::int64_t n = 0; n < steps; ++n) {
      const Real sin_next = sin_k * cos_step_ + cos_k * sin_step_;
      const Real cos_next = cos_k * cos_step_ - sin_k * sin_step_;
      // h (f_k + f_k+1) / 2 = -h (2 + kappa (sin_k + sin_k+1))
      const Real free = s.velocity - h_ * (2 + kappa * (sin_k + sin_next));
      const bool active = s.gap + half_h * s.velocity <= Real(0);
      Real next = free;
      if (active) {
        const Real rebound = -r * s.velocity;
        if (rebound > next) next = rebound;
      }
      s.gap += half_h * (s.velocity + next);
      s.impulse = next - free;
      s.velocity = next;
      ++s.k;
      if ((s.k & 63) == 0) {
        resync(s.k);
      } else {
        sin_k = sin_next;
        cos_k = cos_next;
      }
      observer(s);
    }
    return s;
  }

 private:
  parameters<Real> p_;
  Real h_;
  Real t0_;
  Real cos_step_;
  Real sin_step_;
};

// Impacts and contact phases of a Moreau run, counted as they happen.
template <real_number Real>
struct moreau_bookkeeping {
  std::int64_t impacts = 0;
  std::int64_t contact_phases = 0;  // runs of two or more steps with positive impulse
  std::int64_t run = 0;             // length of the current run of impulsive steps

  // Returns true when this step is an impact.
  bool record(const moreau_state<Real>& s) {
    if (s.impulse > Real(0)) {
      ++run;
      if (run == 1) ++impacts;
      if (run == 2) ++contact_phases;
      return run == 1;
    }
    run = 0;
    return false;
  }
};

}  // namespace chatter
