// Coulomb-limited incremental tangential spring (paper eq. 2; Cundall & Strack 1979).
// The history is one scalar per contact: the elastic tangential displacement xs along the current
// tangent t (in 2D the tangent turns with the normal, so a scalar needs no frame rotation).
// xs grows by the relative tangential displacement of the step; the force K_s xs is capped by
// mu F_n and, on slip, xs is reset onto the cone so the force stays at mu F_n.
#pragma once
#include <cmath>

namespace sedem::tangential_spring {

struct Result {
    double force;      // tangential force magnitude along t acting to close xs (N/m)
    double slip_work;  // work dissipated by slip in this update (J/m), >= 0
};

// xs: history (m), updated in place. dxs: relative tangential displacement this step (m).
// fn: normal force (N/m); only its positive part carries friction.
inline Result update(double &xs, double dxs, double ks, double mu, double fn) {
    xs += dxs;
    double ft = ks * xs;
    const double cap = mu * (fn > 0.0 ? fn : 0.0);
    double work = 0.0;
    if (std::fabs(ft) > cap) {
        const double capped = std::copysign(cap, ft);
        work = capped * (ft - capped) / ks;  // force times slip distance
        ft = capped;
        xs = capped / ks;
    }
    return {ft, work};
}

inline double energy(double ks, double ft) { return ks > 0.0 ? 0.5 * ft * ft / ks : 0.0; }

}  // namespace sedem::tangential_spring
