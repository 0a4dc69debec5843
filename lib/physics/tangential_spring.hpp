// Coulomb-limited incremental tangential spring (paper eq. 2; Cundall & Strack 1979).
// The history is one scalar per contact: the elastic tangential displacement xs along the current
// tangent t (in 2D the tangent turns with the normal, so a scalar needs no frame rotation).
// xs grows by the relative tangential displacement of the step; the force K_s xs is capped by
// mu F_n and, on slip, xs is reset onto the cone so the force stays at mu F_n.
#pragma once
#include <cmath>

namespace sedem::tangential_spring {

// One step of the spring of a contact, as arithmetic and selects so that the force pass's pair
// and wall loops vectorise: xs is the history before the step (m), dxs the relative tangential
// displacement of the step (m), cap = mu max(F_n, 0) (N/m), touch whether the contact exists
// (apart: history and force 0). Returns the new history; ft gets the force along t (N/m), and
// slip_work, when asked for, the work dissipated by slip (J/m, >= 0; 0 when apart). inv_ks is
// 1/K_s (0 for K_s = 0, when nothing slips), precomputed per material pair: the reset onto the
// cone is computed for every contact (branch-free), and as a division it cost Scene A 5% on Zen 3.
template <bool SlipWork>
inline double update(double xs, double dxs, double ks, double inv_ks, double cap, bool touch, double &ft,
                     double &slip_work) {
    double xsn = xs + dxs;
    double f = ks * xsn;
    const bool slip = std::fabs(f) > cap;
    const double capped = std::copysign(cap, f);
    if constexpr (SlipWork) slip_work = touch && slip ? capped * (f - capped) * inv_ks : 0.0;  // force times slip
    xsn = slip ? capped * inv_ks : xsn;
    f = slip ? capped : f;
    ft = touch ? f : 0.0;
    return touch ? xsn : 0.0;
}
inline double energy(double ks, double ft) { return ks > 0.0 ? 0.5 * ft * ft / ks : 0.0; }

}  // namespace sedem::tangential_spring
