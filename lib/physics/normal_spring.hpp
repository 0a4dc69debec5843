// Linear repulsive normal spring (paper eq. 1, broken bond): F_n = K_n (R - r) while the discs
// overlap (R = sum of radii, r = centre distance), zero when apart.
#pragma once

namespace sedem::normal_spring {

inline double force(double kn, double overlap) { return kn * overlap; }
inline double energy(double kn, double overlap) { return 0.5 * kn * overlap * overlap; }

}  // namespace sedem::normal_spring
