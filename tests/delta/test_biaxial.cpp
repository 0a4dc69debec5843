// Biaxial compression (lib/delta/biaxial): the Mohr-Coulomb fit against exact Mohr circles, and
// small samples whose bulk friction follows what granular mechanics says of discs: frictionless
// discs have a low friction angle, frictional ones a high one with no cohesion, the side walls
// hold the confining pressure, and a dense sample dilates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "delta/biaxial.hpp"

using namespace sedem;
using namespace sedem::delta;

namespace {
constexpr double deg = M_PI / 180.0;

BiaxialOptions small_sample(double mu) {
    BiaxialOptions o;
    o.material.density = 2200.0;
    o.material.normal_stiffness = 1e10;
    o.material.shear_stiffness = 2.0 / 7.0 * 1e10;
    o.material.friction = mu;
    o.radius = deposition::RadiusSampler::truncated_exponential(12.5, 31.25, 15.42);  // the half-resolution scenes'
    o.discs = 400;
    o.seed = 3;
    o.threads = 1;
    o.viscous_damping = 1e5;
    o.time_step_safety = 0.3;
    o.confining_pa = {2e6, 10e6};
    o.max_axial_strain = 0.09;
    o.critical_from = 0.05;
    o.compaction_friction = 0.0;  // the densest packing: samples this small jam when compacted looser
    return o;
}

void print(const char *what, const BiaxialResult &r) {
    for (const auto &t : r.tests)
        std::printf("%s: sigma3 %.1f MPa, porosity %.3f, peak %.1f deg at %.3f, critical %.1f deg, compacted %d, %llu steps\n",
                    what, t.confining_pa / 1e6, t.porosity, t.peak_angle_deg, t.peak_axial_strain, t.critical_angle_deg,
                    t.compacted, static_cast<unsigned long long>(t.steps));
    std::printf("%s: peak %.1f +- %.1f deg, c %.3f MPa; critical %.1f deg, c %.3f MPa; %.1f s\n", what,
                r.peak.friction_angle_deg, r.peak.friction_angle_se_deg, r.peak.cohesion_pa / 1e6,
                r.critical.friction_angle_deg, r.critical.cohesion_pa / 1e6, r.wall_time_s);
}
}  // namespace

TEST(Biaxial, MohrCoulombFitRecoversTheEnvelopeOfExactCircles) {
    // Circles tangent to tau = c + sigma tan(phi): q = c cos(phi) + p sin(phi).
    const double phi = 33.0 * deg, c = 0.4e6;
    std::vector<double> p = {1e6, 4e6, 9e6, 20e6}, q;
    for (double pk : p) q.push_back(c * std::cos(phi) + pk * std::sin(phi));
    const MohrCoulombFit f = fit_mohr_coulomb(p, q);
    EXPECT_NEAR(f.friction_angle_deg, 33.0, 1e-9);
    EXPECT_NEAR(f.cohesion_pa, c, 1e-3);
    EXPECT_NEAR(f.mu, std::tan(phi), 1e-12);
    EXPECT_NEAR(f.friction_angle_se_deg, 0.0, 1e-6);
    EXPECT_THROW(fit_mohr_coulomb({1e6}, {0.5e6}), Error);
    EXPECT_THROW(fit_mohr_coulomb({1e6, 1e6}, {0.5e6, 0.6e6}), Error);
}

TEST(Biaxial, FrictionlessDiscsAreWeakFrictionalDiscsStrongAndCohesionless) {
    const BiaxialResult slick = measure_biaxial(small_sample(0.0));
    print("mu 0", slick);
    const BiaxialResult rough = measure_biaxial(small_sample(0.3));
    print("mu 0.3", rough);
    for (const auto *r : {&slick, &rough})
        for (const auto &t : r->tests) {
            EXPECT_TRUE(t.compacted);
            // Dense random disc packings: porosity 0.15-0.2 (frictionless compaction).
            EXPECT_GT(t.porosity, 0.10);
            EXPECT_LT(t.porosity, 0.25);
            // The side walls hold the confining pressure: the mean measured sigma_3 within 10% (the
            // servo lags a few percent behind a sample that dilates fast).
            double s3 = 0;
            for (const auto &rec : t.records) s3 += rec.sigma3_pa;
            s3 /= static_cast<double>(t.records.size());
            EXPECT_NEAR(s3 / t.confining_pa, 1.0, 0.10);
        }
    // Frictionless discs: residual friction angles of about 5-10 deg in 2D (the packing's
    // geometry alone); frictional discs that cannot roll: far above.
    EXPECT_LT(slick.critical.friction_angle_deg, 15.0);
    EXPECT_GT(rough.critical.friction_angle_deg, 25.0);
    EXPECT_GT(rough.peak.friction_angle_deg, slick.peak.friction_angle_deg + 15.0);
    // Linear springs have no stress scale, so the envelopes pass through the origin: to within a
    // fifth of the lowest confining pressure for these small samples, whose angles scatter by
    // 2-3 deg between pressures (measured: |c| 0.02-0.24 MPa at sigma_3 = 2 MPa).
    for (const auto *r : {&slick, &rough}) {
        EXPECT_LT(std::fabs(r->peak.cohesion_pa), 0.2 * 2e6);
        EXPECT_LT(std::fabs(r->critical.cohesion_pa), 0.2 * 2e6);
    }
    // A dense frictional sample dilates as it shears.
    EXPECT_LT(rough.tests.front().records.back().volumetric_strain, 0.0);
}

TEST(Biaxial, BadOptionsAreRefusedBeforeRunning) {
    BiaxialOptions o = small_sample(0.3);
    o.confining_pa = {};
    EXPECT_THROW(measure_biaxial(o), Error);
    o = small_sample(0.3);
    o.confining_pa = {1e6, -1.0};
    EXPECT_THROW(measure_biaxial(o), Error);
    o = small_sample(0.3);
    o.max_axial_strain = 0.6;
    EXPECT_THROW(measure_biaxial(o), Error);
    o = small_sample(0.3);
    o.discs = 3;
    EXPECT_THROW(measure_biaxial(o), Error);
    o = small_sample(0.3);
    o.servo_alpha = 2.0;
    EXPECT_THROW(measure_biaxial(o), Error);
    o = small_sample(0.3);
    o.compaction_friction = -0.1;
    EXPECT_THROW(measure_biaxial(o), Error);
    o = small_sample(0.3);
    o.peak_window = o.max_axial_strain;
    EXPECT_THROW(measure_biaxial(o), Error);
}

// Friction during the compaction jams the discs in a looser packing (the porosity of a deposit
// that settled with its friction on, rather than the densest the radii make).
TEST(Biaxial, CompactionFrictionLoosensTheSample) {
    BiaxialOptions o = small_sample(0.3);
    o.confining_pa = {5e6};
    o.max_axial_strain = 0.02;
    o.critical_from = 0.01;
    const BiaxialResult dense = measure_biaxial(o);
    o.compaction_friction = 0.3;
    const BiaxialResult loose = measure_biaxial(o);
    std::printf("porosity: frictionless compaction %.3f, mu 0.3 compaction %.3f\n", dense.tests[0].porosity,
                loose.tests[0].porosity);
    EXPECT_GT(loose.tests[0].porosity, dense.tests[0].porosity + 0.01);
}
