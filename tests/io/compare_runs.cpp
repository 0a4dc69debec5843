// compare_runs A.h5 B.h5: exits 0 when the two run files hold the same snapshots bit for bit (every
// per-disc array, the boundary, the strain, bond and analysis blocks; not the metadata), else
// prints the first difference and exits 1. Used by the restart tests (tests/cli/check_resume.sh).
#include <cstdio>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.hpp"
#include "io/run_output.hpp"

namespace {
std::string diff;

template <class T> void same(const std::string &what, const std::vector<T> &a, const std::vector<T> &b) {
    if (!diff.empty()) return;
    if (a.size() != b.size()) diff = what + ": " + std::to_string(a.size()) + " against " + std::to_string(b.size()) + " values";
    else if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) diff = what + ": values differ";
}
void same(const std::string &what, double a, double b) { same(what, std::vector<double>{a}, std::vector<double>{b}); }
template <class O, class F> void same_block(const std::string &what, const O &a, const O &b, F &&f) {
    if (!diff.empty()) return;
    if (a.has_value() != b.has_value()) diff = what + ": present in one file only";
    else if (a) f(*a, *b);
}
}  // namespace

int main(int argc, char **argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: compare_runs A.h5 B.h5\n");
        return 2;
    }
    try {
        const std::size_t n = sedem::io::snapshot_count(argv[1]), m = sedem::io::snapshot_count(argv[2]);
        if (n != m) {
            std::printf("compare_runs: %zu against %zu snapshots\n", n, m);
            return 1;
        }
        for (std::size_t k = 0; k < n && diff.empty(); ++k) {
            using S = sedem::io::SnapshotData;
            const S a = sedem::io::read_snapshot(argv[1], k), b = sedem::io::read_snapshot(argv[2], k);
            const std::string at = "snapshot " + std::to_string(k) + " ";
            same(at + "time_ka", a.time_ka, b.time_ka);
            same(at + "model_time_s", a.model_time_s, b.model_time_s);
            same(at + "sea_level_m", a.sea_level_m, b.sea_level_m);
            same(at + "step", std::vector<std::uint64_t>{a.step, a.discs_lost}, std::vector<std::uint64_t>{b.step, b.discs_lost});
            same(at + "id", a.id, b.id);
            using D = std::vector<double>;
            using Row = std::tuple<const char *, const D *, const D *>;
            for (const auto &[name, pa, pb] : std::initializer_list<Row>{
                     {"x", &a.x, &b.x}, {"z", &a.z, &b.z}, {"radius", &a.radius, &b.radius}, {"vx", &a.vx, &b.vx},
                     {"vz", &a.vz, &b.vz}, {"deposition_time_ka", &a.deposition_time_ka, &b.deposition_time_ka},
                     {"segments", &a.segments, &b.segments}, {"segment_radius", &a.segment_radius, &b.segment_radius},
                     {"deposition_depth_m", &a.deposition_depth_m, &b.deposition_depth_m}})
                same(at + name, *pa, *pb);
            same(at + "material", a.material, b.material);
            same(at + "package", a.package, b.package);
            same(at + "segment_body", a.segment_body, b.segment_body);
            same(at + "lithified", a.lithified, b.lithified);
            same_block(at + "strain", a.strain, b.strain, [&](const S::Strain &p, const S::Strain &q) {
                same(at + "strain/max_shear", p.max_shear, q.max_shear);
                same(at + "strain/dilation", p.dilation, q.dilation);
                same(at + "strain/neighbours", p.neighbours, q.neighbours);
            });
            same_block(at + "cumulative_strain", a.cumulative_strain, b.cumulative_strain,
                       [&](const S::CumulativeStrain &p, const S::CumulativeStrain &q) {
                           same(at + "cumulative_strain/max_shear", p.max_shear, q.max_shear);
                       });
            same_block(at + "profile", a.profile, b.profile, [&](const S::Profile &p, const S::Profile &q) {
                same(at + "profile/z", p.z, q.z);
            });
            same_block(at + "front", a.front, b.front, [&](const S::Front &p, const S::Front &q) {
                same(at + "front", std::vector<double>{p.brink_x_m, p.toe_x_m, p.foreset_dip_deg},
                     std::vector<double>{q.brink_x_m, q.toe_x_m, q.foreset_dip_deg});
            });
            same_block(at + "bonds", a.bonds, b.bonds, [&](const S::Bonds &p, const S::Bonds &q) {
                same(at + "bonds/pairs", p.pairs, q.pairs);
                same(at + "bonds/tension", p.tension, q.tension);
                same(at + "bonds/break_pairs", p.break_pairs, q.break_pairs);
            });
        }
    } catch (const sedem::Error &e) {
        std::printf("compare_runs: %s\n", e.what());
        return 2;
    }
    if (!diff.empty()) {
        std::printf("compare_runs: %s\n", diff.c_str());
        return 1;
    }
    std::printf("compare_runs: identical\n");
    return 0;
}
