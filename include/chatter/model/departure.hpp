#pragma once
// How a flight starts: the sine and cosine of its start phase and where the
// convexity of the gap xi changes along it (at the zeros of c, the D and A
// phases). The backward flight from (tau, w) is the forward flight from the
// reflected phase 1/2 - tau (c(1/2 - tau) = c(tau)); reflection keeps the sine
// and negates the cosine, so both directions share this description.
#include "chatter/model/phase.hpp"
#include "chatter/model/state.hpp"
#include "chatter/real.hpp"

namespace chatter {

template <real_number Real>
struct convexity_schedule {
  bool single_piece;    // kappa <= 1: xi is concave throughout
  bool starts_concave;  // the first piece is concave
  Real first_end;       // end of the first piece (s)
  Real concave_length;  // length of each later concave piece
  Real convex_length;   // length of each later convex piece
  // sin and cos of the phase where a concave piece ends (c turns negative); a
  // convex piece ends where the cosine is the opposite. Saves a sincos per piece.
  Real sin_boundary;
  Real cos_concave_end;
};

template <real_number Real>
struct departure {
  Real sin_phase;  // of the start phase, reflected for backward flights
  Real cos_phase;
  convexity_schedule<Real> pieces;
};

// The flight from reduced phase phi in [0, 1), which belongs to `set` (a D or A
// phase is taken to be exactly tau_d or tau_a), running in direction d.
template <real_number Real>
departure<Real> depart(const phase_geometry<Real>& g, const Real& phi, phase_set set, direction d) {
  const bool back = d == direction::backward;
  departure<Real> out{
      Real(0),
      Real(0),
      {!g.lifts_off, true, Real(0), g.sticking_length, g.lift_off_length, g.sin_boundary, g.cos_detachment}};
  convexity_schedule<Real>& pieces = out.pieces;
  switch (set) {
    case phase_set::detachment:  // forward: enters L; backward: enters S
    case phase_set::attachment:  // forward: enters S; backward: enters L
      out.sin_phase = g.sin_boundary;
      out.cos_phase = set == phase_set::detachment ? g.cos_detachment : Real(-g.cos_detachment);
      pieces.starts_concave = (set == phase_set::attachment) != back;
      pieces.first_end = pieces.starts_concave ? g.sticking_length : g.lift_off_length;
      break;
    case phase_set::lift_off:
    case phase_set::sticking: {
      sin_cos_pi(Real(2 * phi), out.sin_phase, out.cos_phase);
      pieces.starts_concave = set == phase_set::sticking;
      if (g.lifts_off) {
        // Distance, in the direction of the flight, to the end of the current phase set.
        const Real end = set == phase_set::sticking ? (back ? g.tau_a : g.tau_d) : (back ? g.tau_d : g.tau_a);
        Real dist = back ? Real(phi - end) : Real(end - phi);
        if (dist < Real(0)) dist += 1;
        pieces.first_end = dist;
      }
      break;
    }
  }
  if (back) out.cos_phase = -out.cos_phase;  // reflection theta -> pi - theta
  return out;
}

}  // namespace chatter
