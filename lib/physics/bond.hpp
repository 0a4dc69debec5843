// Breakable elastic bond between two discs (paper eq. 1, after Mora & Place 1993): the bonded
// pair is held together by a normal spring that pulls when the centre distance r exceeds the
// bond's equilibrium distance L, F_n = K_bn (r - L) for L < r, and by a shear spring
// F_s = K_bs u_s on the relative tangential displacement u_s of the contact point since the bond
// was made (the same incremental displacement the tangential contact spring takes, with no
// Coulomb cap). L is R = r_a + r_b for a bond made between touching discs (eq. 1), or the
// distance at which a bond was made stress-free between discs a little apart (Simulation::
// bond_touching_where). Compression (r < R) is the contact law's: with K_bn = K_n and L = R the
// normal force is eq. 1's K_n (r - R) on both sides of R. The shear spring acts in parallel with
// the frictional contact spring while the discs touch.
//
// The bond breaks, irreversibly, when its tension reaches the tensile strength T (N/m), i.e. at
// the breaking separation r_0 = L + T / K_bn of eq. 1, or its shear force reaches the shear
// strength S (N/m); from that evaluation on it exerts nothing. A bond transmits no moment
// (no bending spring): bonded rotating discs may roll over one another.
#pragma once
#include <cmath>
#include <cstdint>

namespace sedem::bond {

// Why a bond broke (= sedem_bond_break_mode).
enum Mode : std::uint8_t { intact = 0, tension = 1, shear = 2 };

struct Params {
    double kn = 0.0;       // K_bn, N/m per m
    double ks = 0.0;       // K_bs, N/m per m
    double tensile = 0.0;  // T, N/m
    double shear = 0.0;    // S, N/m
};

// One evaluation of a bond at centre distance d (m) with equilibrium distance L (m): us is its
// shear displacement before the evaluation (m), dus the relative tangential displacement since
// (m). Sets fn (tension, >= 0, N/m) and fs (shear force along t, N/m) to the bond's force, or
// both to 0 when it breaks, and returns the mode it broke in (intact if it holds); us is updated.
// tension_at / shear_at get the forces it held at the evaluation (what it broke at).
inline Mode evaluate(double d, double L, double &us, double dus, const Params &p, double &fn, double &fs,
                     double &tension_at, double &shear_at) {
    const double stretch = d - L;
    us += dus;
    tension_at = stretch > 0.0 ? p.kn * stretch : 0.0;
    shear_at = p.ks * us;
    const Mode m = tension_at >= p.tensile ? tension : std::fabs(shear_at) >= p.shear ? shear : intact;
    fn = m == intact ? tension_at : 0.0;
    fs = m == intact ? shear_at : 0.0;
    return m;
}

// Elastic energy stored in an intact bond (J/m).
inline double energy(double d, double L, double us, const Params &p) {
    const double stretch = d - L > 0.0 ? d - L : 0.0;
    return 0.5 * p.kn * stretch * stretch + 0.5 * p.ks * us * us;
}

}  // namespace sedem::bond
