// One node's update in grow's explicit step (docs/design.md section 4.8):
// per component c, v' = (v + (f - gamma Vn0 v) / (rho Vn0) h) mask and
// x' = x + v' h.
//
// Simulation's step (simulation.cpp, move_nodes) and the sub-step prediction
// (substep.cpp, step_displacement) both call this one function, so that the
// displacement predicted for a step is, to the bit, the one the step then
// makes: the expressions and their order live here only. It is inline in a
// header so that each caller's loop compiles it as if written in place, and
// the writes are a compile-time switch (kMove) rather than null checks: the
// step's loop then has the shape it always had, in which the compiler fuses
// x + v' h into one multiply-add; a shape that computes v' h once for
// several uses rounds it separately and moves nodes by other bits.
#pragma once

namespace foldkit {

// Loops over nodes (the step's update, the sub-step prediction) run in
// parallel from this many nodes on; below it starting the threads costs
// more than the loop saves. One constant,
// so that the step and its prediction switch at the same size.
inline constexpr int kParallelMinNodes = 2048;

// Node i's update for a step of h (model time units); returns |v'|^2 summed
// in x, y, z order (model units^2 per unit time^2; NaN stays NaN).
// x, v, f: #V x 3 row-major xyz (Points' data()): positions (model units),
// velocities (model units per unit time) and the step's nodal forces f of
// section 4.8. vn0_i: the node's grown reference volume (model units^3,
// > 0). mask: #V x 3 velocity factors (1 free, 0 held) or null. rho:
// density; gamma: damping per unit volume.
// kMove: also write v' to v_out[3i..3i+2] and x' to x_out[3i..3i+2] (each
// component is read before it is written, so x_out, v_out may be x, v), and
// when ke is not null add the node's kinetic-energy term
// sum_c 0.5 rho Vn0 v_c v'_c to ke[i]. Without kMove, x, x_out, v_out and ke
// are not touched (pass null).
template <bool kMove>
inline double node_step(int i, const double* x, const double* v, const double* f, double vn0_i,
                        const double* mask, double rho, double gamma, double h, double* x_out,
                        double* v_out, double* ke) {
  const double inv_m = 1.0 / (rho * vn0_i);
  double s = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double v0 = v[3 * i + c];
    const double fi = f[3 * i + c] - gamma * vn0_i * v0;
    double vi = v0 + fi * inv_m * h;
    if (mask) vi *= mask[3 * i + c];
    if constexpr (kMove) {
      if (ke) ke[i] += 0.5 * rho * vn0_i * v0 * vi;
      v_out[3 * i + c] = vi;
      x_out[3 * i + c] = x[3 * i + c] + vi * h;
    }
    s += vi * vi;
  }
  return s;
}

}  // namespace foldkit
