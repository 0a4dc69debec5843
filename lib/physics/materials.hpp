// Materials and the mixing rule for contacts between two different materials.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace sedem {

struct Material {
    double density = 2200.0;            // kg/m^3
    double normal_stiffness = 1e10;     // N/m per metre
    double shear_stiffness = 2.0 / 7.0 * 1e10;
    double friction = 0.5;
    double normal_damping_ratio = 0.0;  // zeta
    double rolling_friction = 0.0;      // mu_r (rolling resistance; physics/rolling_resistance.hpp)
    double rolling_damping_ratio = 0.3; // eta_r (Ai et al. 2011's choice)
};

// Parameters of one contact type (a material pair). The dashpot coefficient needs the pair's
// reduced mass, so the ratio is kept and the coefficient formed per contact.
struct ContactParams {
    double kn, ks, mu, zeta;
    double inv_ks;  // 1/ks (m/N), 0 when ks is 0: the tangential spring's slip multiplies instead of dividing
    double mu_r, eta_r;  // rolling friction and rolling damping ratio
    double root_kn;      // sqrt(kn), for the rolling dashpot
};

// Zero if either is zero (a frictionless, shear-free material keeps K_s = 0, not 0/0).
inline double harmonic_mean(double a, double b) { return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

// Documented rule (sedem.h): stiffnesses harmonic mean, friction and rolling friction minimum,
// damping ratios mean.
inline ContactParams mix(const Material &a, const Material &b) {
    const double kn = harmonic_mean(a.normal_stiffness, b.normal_stiffness);
    const double ks = harmonic_mean(a.shear_stiffness, b.shear_stiffness);
    return {kn, ks, std::min(a.friction, b.friction), 0.5 * (a.normal_damping_ratio + b.normal_damping_ratio),
            ks > 0.0 ? 1.0 / ks : 0.0, std::min(a.rolling_friction, b.rolling_friction),
            0.5 * (a.rolling_damping_ratio + b.rolling_damping_ratio), std::sqrt(kn)};
}

// Dense n x n table, rebuilt when a material is added (rare).
struct ContactTable {
    int n = 0;
    std::vector<ContactParams> pair;  // pair[a * n + b]
    // Per material, sqrt(3/2 pi rho): a disc's sqrt(I + m r^2) is r^2 times this (m = rho pi r^2,
    // I = m r^2 / 2), which rolling resistance needs (physics/rolling_resistance.hpp).
    std::vector<double> rim_coef;
    void rebuild(const std::vector<Material> &m) {
        n = static_cast<int>(m.size());
        pair.resize(static_cast<size_t>(n) * n);
        rim_coef.resize(static_cast<size_t>(n));
        for (int a = 0; a < n; ++a) {
            rim_coef[a] = std::sqrt(1.5 * M_PI * m[a].density);
            for (int b = 0; b < n; ++b) pair[a * n + b] = mix(m[a], m[b]);
        }
    }
    const ContactParams &operator()(int a, int b) const { return pair[a * n + b]; }
};

}  // namespace sedem
