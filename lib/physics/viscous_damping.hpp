// Global viscous damping on each disc, F = -nu v (paper eq. 4): damps waves reflected from the
// rigid boundaries so kinetic energy does not build up in the closed system.
#pragma once

namespace sedem::viscous_damping {

inline double force(double nu, double v) { return -nu * v; }

}  // namespace sedem::viscous_damping
