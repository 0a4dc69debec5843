// Writes a small run file (and its XDMF) with lib/io, for the cross-language checks in
// tests/io/CMakeLists.txt: tools/plot_delta.py and, when installed, ParaView must read it.
// usage: write_sample_run OUT.h5   (snapshots at 0, 100, 200 ka with 0, 30, 60 discs; the XDMF
// index and the VTK series beside it)
#include <cmath>
#include <cstdio>
#include <exception>

#include "io/run_output.hpp"

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.h5\n", argv[0]);
        return 2;
    }
    try {
        sedem::io::RunMetadata m;
        m.scene_text = "# sample run written by tests/io/write_sample_run.cpp\n";
        m.library_version = "0.1.0";
        m.start_time_utc = "2025-01-01T00:00:00Z";
        m.seed = 42;
        m.model_seconds_per_ka = 79.49;
        m.packet_ka = 40.0;
        m.duration_ka = 200.0;
        sedem::io::RunWriter w(argv[1], m, true);  // with the VTK series
        for (int k = 0; k < 3; ++k) {
            sedem::io::SnapshotData s;
            s.time_ka = 100.0 * k;
            s.model_time_s = s.time_ka * m.model_seconds_per_ka;
            s.sea_level_m = 0.4 * s.time_ka;
            s.step = 1000u * unsigned(k);
            const double slip = 2.0 * s.time_ka, hx = 0.5 * slip, hz = -std::sqrt(3.0) / 2 * slip;
            for (int i = 0; i < 30 * k; ++i) {
                // A wedge of touching discs (radius 10 m) in rows above the footwall.
                const int row = i / 10, col = i % 10;
                s.id.push_back(std::uint64_t(i));
                s.x.push_back(500.0 + 20.0 * col + 10.0 * (row % 2));
                s.z.push_back(-70.0 + 17.32 * row);
                s.radius.push_back(10.0);
                s.vx.push_back(0.0);
                s.vz.push_back(-0.001 * i);
                s.deposition_time_ka.push_back(s.time_ka * double(i) / (30.0 * k));
                s.material.push_back(0);
                s.package.push_back(i / 5);
                s.packet.push_back(int(s.deposition_time_ka.back() / m.packet_ka));
            }
            s.segments = {0.0, -80.0, 1000.0, -80.0,                            // footwall top
                          1000.0 - 500.0, -80.0 - 866.0, 1000.0, -80.0,          // fault scarp
                          1000.0 + hx, -80.0 + hz, 3000.0 + hx, -80.0 + hz};     // hanging wall
            s.segment_body = {0, 0, 1};
            s.body_names = {"footwall", "hanging_wall"};
            w.write(s);
        }
        w.close();
        std::printf("wrote %s and %s\n", w.h5_path().c_str(), w.xdmf_path().c_str());
    } catch (const std::exception &e) {
        std::fprintf(stderr, "write_sample_run: %s\n", e.what());
        return 1;
    }
    return 0;
}
