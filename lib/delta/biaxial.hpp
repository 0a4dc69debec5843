// Biaxial compression: the bulk friction of a disc material, as Hardy (2018) calibrated his
// elements ("bulk coefficient of friction c. 0.70 (phi c. 35 deg), no cohesion") besides the angle
// of repose (docs/calibration.md).
//
// Procedure (measure_biaxial), for each confining pressure sigma_3:
//   1. Sample: `discs` discs with radii drawn from `radius`, at rest on a jittered grid (spacing
//      2.2 r_max) in a box of height `aspect` x width, no gravity. The box is four rigid,
//      frictionless walls (bodies), each one segment that runs past the others' ends, so that a
//      wall's force is normal to it and its stress is exact: sigma = (sum of K_n x overlap of the
//      discs touching it) / (length of the sample side).
//   2. Isotropic compaction with interparticle friction `compaction_friction` (0: frictionless,
//      the densest packing the radii make; more friction jams the discs in a looser packing, as
//      a deposit that settled under gravity with its friction on): every
//      wall is servo-controlled towards sigma_3 (below) until both stresses are within
//      `tolerance` of sigma_3 and the discs' kinetic energy is below `settle_ke_ratio` x (elastic
//      energy scale sigma_3^2 A / K_n), or for at most `compaction_max_strain` / strain rate.
//   3. The compacted discs go into a new simulator with the material's friction (and the
//      scene's rotation, damping and time step), and the walls hold sigma_3 again for
//      `hold_time_units` x sqrt(m_mean / K_n) x 1000.
//   4. Shear: the top and bottom walls close at a constant axial strain rate (each at half the
//      rate x height); the side walls hold sigma_3 by servo. The strain rate is set from the
//      inertial number I = rate x d_mean x sqrt(density / sigma_3) = `inertial_number`, so the
//      test is quasi-static whatever the radii and pressure. Recorded every `record_every` axial
//      strain: axial strain, sigma_1 (top and bottom), sigma_3 (sides), volumetric strain.
//   5. Angles: the mobilised friction angle is asin((sigma_1 - sigma_3) / (sigma_1 + sigma_3)).
//      Peak: its largest value for the stresses averaged over `peak_window` of axial strain
//      around a record; critical state: its mean over axial strains from `critical_from` to
//      `max_axial_strain`.
// Then over all pressures a Mohr-Coulomb envelope: a least-squares line through the Mohr
// circles' tops, q = a + p sin(phi) with p = (sigma_1 + sigma_3) / 2 and q = (sigma_1 - sigma_3)
// / 2, gives phi and the cohesion intercept c = a / cos(phi), with their standard errors from the
// fit's residuals; once for the peaks and once for the critical states.
//
// Servo: a wall moves at v = alpha (F_target - F) / (K_n max(1, N_c) dt_ctrl), capped at
// max_wall_strain_rate x the sample's size, where F is the wall's force per metre, N_c the
// discs touching it and dt_ctrl the time between two updates (PFC's classic rule: with alpha < 1
// the wall closes the force gap in a few updates without overshoot).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "deposition/planner.hpp"
#include "physics/materials.hpp"
#include "scene/scene_spec.hpp"

namespace sedem::delta {

struct BiaxialProgress {
    double confining_pa = 0.0;
    const char *stage = "";         // "compaction", "hold", "shear"
    double axial_strain = 0.0;
    double friction_angle_deg = 0.0;  // mobilised, shear stage only
};

struct BiaxialOptions {
    Material material;              // its friction acts only from stage 3 on
    // Interparticle mu during the compaction (stage 2). 0.1 packs the half-resolution and demo
    // radii to porosity 0.17-0.18, that of the experiments' deposits (docs/calibration.md);
    // frictionless compaction packs them denser (0.16).
    double compaction_friction = 0.1;
    deposition::RadiusSampler radius = deposition::RadiusSampler::truncated_exponential(6.25, 15.625, 7.71);
    bool rotation = false;
    std::size_t discs = 1000;
    std::uint64_t seed = 1;
    int threads = 1;                // 0: OpenMP default
    double viscous_damping = 1e5;   // nu, kg/s per metre (0: none)
    double time_step_safety = 0.1;
    std::vector<double> confining_pa = {1e6, 5e6, 20e6};
    double aspect = 2.0;            // sample height / width
    double inertial_number = 1e-3;  // sets the axial strain rate
    double max_axial_strain = 0.15;
    double critical_from = 0.10;
    double record_every = 0.0025;   // axial strain between records
    double peak_window = 0.01;      // axial strain over which the peak's stresses are averaged
    double tolerance = 0.01;        // relative stress error accepted at the end of compaction
    double settle_ke_ratio = 1e-4;
    double compaction_max_strain = 1.0;  // bounds each compaction at this / (2 x the lowest pressure's shear rate) (s)
    double hold_time_units = 2.0;
    double servo_alpha = 0.5;
    double max_wall_strain_rate = 0.0;  // 1/s; 0: 2 x the axial strain rate
    int control_every = 5;          // steps between servo updates
    std::function<void(const BiaxialProgress &)> progress;
};

struct BiaxialRecord {
    double axial_strain, sigma1_pa, sigma3_pa, volumetric_strain;
};

struct BiaxialTest {
    double confining_pa = 0.0;
    double axial_strain_rate = 0.0;     // 1/s
    double porosity = 0.0;              // after compaction (sample area minus disc area) / area
    double width_m = 0.0, height_m = 0.0;  // after compaction
    bool compacted = false;             // stage 2 reached its tolerance
    double peak_angle_deg = 0.0, peak_axial_strain = 0.0, peak_sigma1_pa = 0.0, peak_sigma3_pa = 0.0;
    double critical_angle_deg = 0.0, critical_sigma1_pa = 0.0, critical_sigma3_pa = 0.0;
    std::vector<BiaxialRecord> records;
    std::uint64_t steps = 0;
};

struct MohrCoulombFit {
    double friction_angle_deg = 0.0, friction_angle_se_deg = 0.0;
    double cohesion_pa = 0.0, cohesion_se_pa = 0.0;
    double mu = 0.0;                // tan(friction angle): the bulk coefficient of friction
};

struct BiaxialResult {
    std::vector<BiaxialTest> tests;   // one per confining pressure, in the order given
    MohrCoulombFit peak, critical;
    double time_step_s = 0.0, wall_time_s = 0.0;
};

// Options for a scene's supply material and radii, its rotation, damping, time-step factor, seed
// and threads (as repose_options_from_scene).
BiaxialOptions biaxial_options_from_scene(const scene::SceneSpec &spec);

// Runs one test per confining pressure and fits the envelopes. Throws sedem::Error on bad options
// (before running).
BiaxialResult measure_biaxial(const BiaxialOptions &options);

// The Mohr-Coulomb line through (p, q) points (Pa): q = c cos(phi) + p sin(phi). Needs >= 2
// points with different p; the standard errors need >= 3 (else 0).
MohrCoulombFit fit_mohr_coulomb(const std::vector<double> &p, const std::vector<double> &q);

}  // namespace sedem::delta
