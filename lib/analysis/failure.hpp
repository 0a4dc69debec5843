// Failure depth at a delta front: how deep below the surface the deepest connected band of
// localised shear reaches (docs/analysis.md, section "Failure depth"). Pure function on arrays.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>

namespace sedem::analysis {

// Bits of Failure::flags, equal to sedem_failure_flag.
namespace failure_flag {
inline constexpr std::uint32_t front = 1u << 0;  // the front had a brink and a toe: a zone to search
inline constexpr std::uint32_t band = 1u << 1;   // a band reaching into the zone was found
}  // namespace failure_flag

struct FailureOptions {
    int direction = 1;                      // +1: progradation towards +x, -1: towards -x
    double band_strain = 0.01;              // a disc is localised where its shear strain >= this
    double link_factor = 1.5;               // two localised discs connect when their centres lie
                                            // within link_factor x (r_i + r_j)
    double min_band_extent_m = 0.0;         // a band spans at least this much (m); 0 = 10 mean radii
    double landward_margin_fraction = 0.5;  // the zone starts this fraction of the front height
                                            // landward of the brink (slump heads lie behind it)
};

struct Failure {
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    std::uint32_t flags = 0;
    double depth_m = nan;            // deepest band's depth below the profile (m)
    double depth_fraction = nan;     // depth_m / front height
    double deepest_x_m = nan, deepest_z_m = nan;  // centre of the band's deepest disc in the zone
    std::size_t band_discs = 0;      // discs in that band (in and out of the zone)
    double band_x_min_m = nan, band_x_max_m = nan;  // x-range of that band's disc centres
    std::size_t bands = 0;           // bands of at least min_band_extent_m reaching into the zone
    std::size_t localised_discs = 0; // discs at or above band_strain (anywhere)
    double min_band_extent_used_m = nan;
};

struct FailureInput {
    std::size_t n_discs = 0;
    const double *disc_xz = nullptr;       // centres, x z pairs (m)
    const double *radii = nullptr;         // m, > 0
    const double *shear_strain = nullptr;  // per disc; NaN = not measured (never localised)
    std::size_t n_profile = 0;
    const double *profile_x = nullptr;     // strictly ascending (m)
    const double *profile_z = nullptr;     // m; NaN samples are left out
    // The front of that profile: the zone is searched only when both are finite and height > 0.
    double brink_x_m = Failure::nan, toe_x_m = Failure::nan, front_height_m = Failure::nan;
};

void check_failure_options(const FailureOptions &o);  // throws, naming the field

// Throws on bad input (non-finite centres, radii not > 0, infinite strain, a bad profile). A
// front without a brink or toe, or no band, is a result (flags), not an error.
Failure measure_failure_depth(const FailureInput &in, const FailureOptions &o);

}  // namespace sedem::analysis
