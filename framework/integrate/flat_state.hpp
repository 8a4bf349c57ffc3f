#pragma once
// The flat state of a scene, for generic ODE integrators: the integrated state
// as one vector
//   [x(N) y(N) vx(N) vy(N) omega(N) history(H)]
// in 2D and
//   [x y z vx vy vz omega_x omega_y omega (N each) history(H)]
// in 3D
// (N particles, H contact-history entries), its right-hand side, the scale of
// each component (what makes an absolute tolerance meaningful), and a check
// that the scene's state is finite.
#include <cstddef>
#include <string>
#include <vector>

#include "framework/engine/scene.hpp"

namespace coagulum::ode {

// The length of the flat state; it changes when contacts are made or broken.
std::size_t flat_size(const Scene& scene);
// Copies the scene's state and history into y (flat_size(scene) entries).
void pack(const Scene& scene, double* y);
// Copies y (flat_size(scene) entries) into the scene's state and history; the
// time is left as it is.
void unpack(Scene& scene, const double* y);
// The right-hand side dy/dt at time t and flat state y, into ydot: the
// velocities, the accelerations F/m and M/I, and the history rates of
// Scene::compute (one evaluation). The scene's own state is not touched.
void rhs(const Scene& scene, double t, const double* y, double* ydot);

// The scale of every component of the flat state:
//   positions  R_p                 (the particle size)
//   velocities v_T = sqrt(k_B T/m) (thermal speed: an error of eps v_T in an
//                                   approach speed v is an energy error of
//                                   eps (m v v_T) = eps sqrt(2 Pe) k_B T)
//   spins      v_T / R_p
//   history    delta_c             (springs are lengths on the contact scale;
//                                   R_p when the scene has no contact model)
// An integrator's dimensionless `atol` multiplies these. The drag relaxation
// speed R_p/tau (86 m/s at the defaults) is not used: it exceeds every speed
// the particles reach by two orders and would leave slow approaches, where the
// outcome of a collision is decided, without absolute error control.
std::vector<double> component_scales(const Scene& scene);

// Throws Error when any entry of the scene's state or history is not finite,
// naming `who`, the time, and `hint` (what to change).
void require_finite(const Scene& scene, const std::string& who, const std::string& hint);

}  // namespace coagulum::ode
