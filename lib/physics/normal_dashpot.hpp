// Linear normal dashpot in parallel with the normal spring: F = -c v_n with
// c = 2 zeta sqrt(m_eff K_n), m_eff the reduced mass (the disc's mass against a rigid boundary).
// The total normal force is not clipped at zero, so the contact follows the analytic linear
// spring-dashpot solution and ends when the overlap returns to zero (restitution
// e = exp(-zeta pi / sqrt(1 - zeta^2)), duration pi / (omega_0 sqrt(1 - zeta^2))).
#pragma once
#include <cmath>

namespace sedem::normal_dashpot {

inline double coefficient(double zeta, double kn, double reduced_mass) {
    return 2.0 * zeta * std::sqrt(reduced_mass * kn);
}
// v_n > 0 when the surfaces separate.
inline double force(double c, double v_n) { return -c * v_n; }

}  // namespace sedem::normal_dashpot
