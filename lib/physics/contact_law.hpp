// The contact law: one contact, disc-disc or disc-wall, from its geometry and relative motion to
// its forces, torque and dissipation. The stepper's pair and wall loops both call it; they only
// find the geometry (normal, overlap, lever arms) and the relative motion, and turn the law's
// normal and tangential force into vectors on their discs.
//
// The law is composed at compile time from the effect mask (physics/effects.hpp), in the manner of
// LIGGGHTS' contact sub-models but without virtual calls: a sub-model that is off is not in the
// code. Each sub-model is one file in this folder:
//   normal      normal_spring.hpp (always) [+ normal_dashpot.hpp: SEDEM_EFFECT_NORMAL_DASHPOT]
//   tangential  tangential_spring.hpp (always; the Coulomb cap uses the contact's friction)
//   rolling     rolling_resistance.hpp (SEDEM_EFFECT_ROLLING_RESISTANCE; needs rotation)
// and declares its per-contact history, doubles the lists keep per contact and carry over
// rebuilds, checkpoints and snapshots without knowing what they mean (history_size, slots below).
//
// Conventions. A contact is between a and b: a disc pair's discs i (a) and j (b), or a wall (a)
// and a disc (b). n is the unit normal from a to b and t = (-n_y, n_x). The law's normal force
// fn > 0 pushes b along +n (and a along -n); its tangential force ft acts on a along +t (and on b
// along -t). The relative tangential displacement of a step is that of b's contact point minus
// a's, along t. Everything is per metre of disc thickness (N/m, J/m), as in the rest of sedem.
//
// Written as arithmetic and selects, so that the loops that inline it vectorise: a contact that
// does not touch computes the same arithmetic and is masked to zero, history included.
#pragma once
#include <cstddef>
#include <cstdint>

#include "physics/effects.hpp"
#include "physics/materials.hpp"
#include "physics/normal_dashpot.hpp"
#include "physics/normal_spring.hpp"
#include "physics/rolling_resistance.hpp"
#include "physics/tangential_spring.hpp"

namespace sedem {

// Doubles of history per contact for an effect mask: the one runtime statement of what each
// ContactLaw<Effects<Mask>> declares (the stepper asserts that they agree).
constexpr std::size_t contact_history_size(std::uint32_t mask) {
    return 1 + ((mask & effect::rolling_resistance) ? 1 : 0);
}
// The most any mask declares (sizes fixed-length copies of one contact's history).
constexpr std::size_t max_contact_history = 2;

template <class E> struct ContactLaw {
    // History slots of one contact: hist[slot * stride] (the lists keep each slot of all their
    // contacts together: core/contacts.hpp).
    static constexpr std::size_t tangential_slot = 0;  // the tangential spring's elastic displacement (m)
    static constexpr std::size_t rolling_slot = 1;     // the rolling spring's torque (N m/m), with rolling
    static constexpr std::size_t history_size = E::rolling ? 2 : 1;
    static_assert(!E::rolling || E::rotation, "rolling resistance needs rotation");

    // What rolling resistance needs of a contact besides the rest (read only with it):
    //   wr         omega_a - omega_b (rad/s; a wall's omega is its body's), at the half step
    //   r_roll     the rolling radius R_r (m)
    //   root_i     sqrt(I_r), the root of the contact's rolling inertia (physics/rolling_resistance.hpp)
    //   mu_r       the contact's rolling friction, eta_r its rolling damping ratio
    //   root_kn    sqrt(K_n)
    // Out: mr, the rolling torque on a (N m/m; on b it is -mr).
    struct Rolling {
        double wr, r_roll, root_i, mu_r, eta_r, root_kn;
    };

    // The relative motion of one contact over the step, as the loops find it.
    //   vn   normal velocity of b relative to a (m/s, > 0 separating), at the predicted end-of-step
    //        velocities; read only with the dashpot
    //   dxs  relative tangential displacement of the step (m)
    // Parameters: kn, ks (N/m per m), inv_ks (1/ks, 0 for ks = 0), mu the friction of this contact
    // (the material pair's, or the wall body's), zeta the normal damping ratio, m_red the reduced
    // mass (kg/m; the disc's own against a wall), dt the step (s; 0 for a force-only pass).
    // hist, stride: the contact's history_size doubles, hist[slot * stride], updated in place.
    // Out: fn, ft (N/m), and with energy tracking diss, the work dissipated over the step (J/m).
    static inline void evaluate(bool touch, double overlap, double vn, double dxs, double kn, double ks, double inv_ks,
                                double mu, double zeta, double m_red, double dt, double *hist, std::size_t stride,
                                double &fn, double &ft, double &diss, const Rolling &rl, double *mr) {
        fn = touch ? normal_spring::force(kn, overlap) : 0.0;
        diss = 0.0;
        if constexpr (E::dashpot) {
            const double c = normal_dashpot::coefficient(zeta, kn, m_red);
            fn += touch ? normal_dashpot::force(c, vn) : 0.0;
            if constexpr (E::energy) diss += touch ? c * vn * vn * dt : 0.0;
        } else {
            (void)vn; (void)zeta; (void)m_red;
        }
        double slip_work = 0.0;
        hist[tangential_slot * stride] = tangential_spring::update<E::energy>(hist[tangential_slot * stride], dxs, ks, inv_ks,
                                                                      mu * (fn > 0.0 ? fn : 0.0), touch, ft, slip_work);
        if constexpr (E::energy) diss += slip_work;
        if constexpr (E::rolling) {
            const double kr = rolling_resistance::stiffness(kn, rl.mu_r, rl.r_roll);
            const double cr = rolling_resistance::dashpot(rl.eta_r, rl.mu_r, rl.r_roll, rl.root_kn, rl.root_i);
            double work = 0.0;
            hist[rolling_slot * stride] = rolling_resistance::update<E::energy>(hist[rolling_slot * stride], rl.wr, dt, kr, cr,
                                                                        rl.mu_r * rl.r_roll * (fn > 0.0 ? fn : 0.0), touch,
                                                                        *mr, work);
            if constexpr (E::energy) diss += work;
        } else {
            (void)rl; (void)mr; (void)stride;
        }
    }

    // Elastic energy stored in a touching contact (J/m): its springs at the current overlap and
    // history; mu_r and r_roll as in Rolling.
    static double elastic_energy(const ContactParams &cp, double mu_r, double r_roll, double overlap, const double *hist,
                                 std::size_t stride) {
        double e = normal_spring::energy(cp.kn, overlap) + tangential_spring::energy(cp.ks, cp.ks * hist[tangential_slot * stride]);
        if constexpr (E::rolling)
            e += rolling_resistance::energy(rolling_resistance::stiffness(cp.kn, mu_r, r_roll), hist[rolling_slot * stride]);
        else
            (void)mu_r, (void)r_roll, (void)stride;
        return e;
    }
};

}  // namespace sedem
