// Rolling resistance: the elastic-plastic spring-dashpot model of Ai, Chen, Rotter & Ooi (2011,
// Powder Technology 206:269), their "type C", in 2D. A contact between a and b resists the
// relative rotation of a against b with a torque M = M_k + M_d on a (and -M on b):
//   spring   M_k -= k_r dtheta_r each step, dtheta_r = (omega_a - omega_b) dt, capped at
//            |M_k| <= M_m = mu_r R_r F_n (full mobilisation: the spring stays on the cap);
//   dashpot  M_d = -C_r (omega_a - omega_b) while the spring is below the cap, 0 at it (their
//            phi = 0), C_r = eta_r 2 sqrt(I_r k_r);
// with R_r the rolling radius, k_r = 2.25 K_n mu_r^2 R_r^2 (N per rad, per metre of thickness:
// their k_r with the 2D normal stiffness) and I_r the rolling inertia. Against a wall R_r = r and
// I_r = I + m r^2 (= 3/2 m r^2), as theirs. Between two discs R_r = r_a r_b / d (d the centre
// distance: theirs, r_a r_b / (r_a + r_b), within the overlap) and I_r = min(J_a, J_b) / 2 with
// J = I + m r^2: theirs, J_a J_b / (J_a + J_b), for equal discs, and between half and all of it
// otherwise; so the pair loop needs no division or square root of its own (sqrt(J) is r^2 times
// a constant of the disc's material, ContactTable::rim_coef).
// On a disc resting on a slope, the cap holds it while tan(theta) <= mu_r (for R_r = r); a disc
// rolling on a flat floor loses mu_r m g per metre rolled. The history is M_k (N m/m), one double.
#pragma once
#include <cmath>

namespace sedem::rolling_resistance {

inline double stiffness(double kn, double mu_r, double r_roll) { return 2.25 * kn * mu_r * mu_r * r_roll * r_roll; }
constexpr double half_root = 0.70710678118654752440;  // sqrt(1/2)
// C_r = 2 eta_r sqrt(I_r k_r) = 3 eta_r mu_r R_r sqrt(K_n) sqrt(I_r), from the roots the pass holds.
inline double dashpot(double eta_r, double mu_r, double r_roll, double root_kn, double root_i) {
    return 3.0 * eta_r * mu_r * r_roll * root_kn * root_i;
}

// One step of the rolling spring-dashpot, branch-free like the tangential spring: mk the spring's
// torque before the step, wr = omega_a - omega_b (rad/s), dt the step (s), cap = mu_r R_r F_n+,
// touch whether the contact exists (apart: history and torque 0). Returns the spring's new torque;
// m gets the torque on a (N m/m) and work, when asked for, the work the step dissipates (J/m, by
// the dashpot and by rolling at the cap).
template <bool Work>
inline double update(double mk, double wr, double dt, double kr, double cr, double cap, bool touch, double &m,
                     double &work) {
    const double trial = mk - kr * wr * dt;
    const bool plastic = std::fabs(trial) > cap;
    const double mkn = plastic ? std::copysign(cap, trial) : trial;
    const double md = plastic ? 0.0 : -cr * wr;
    if constexpr (Work) {
        // At the cap the relative rotation beyond the spring's reach, (|trial| - cap) / k_r, turns
        // against the cap's torque.
        const double beyond = plastic && kr > 0.0 ? (std::fabs(trial) - cap) * cap / kr : 0.0;
        work = touch ? beyond + cr * wr * wr * dt * (plastic ? 0.0 : 1.0) : 0.0;
    }
    m = touch ? mkn + md : 0.0;
    return touch ? mkn : 0.0;
}
inline double energy(double kr, double mk) { return kr > 0.0 ? 0.5 * mk * mk / kr : 0.0; }

}  // namespace sedem::rolling_resistance
