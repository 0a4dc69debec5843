// VTK XML series of a run (docs/output-format.md, "VTK series").
#include "io/vtk_series.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace sedem::io {
namespace {

std::string stem_of(const std::string &h5_path) {
    const auto slash = h5_path.find_last_of('/');
    const auto dot = h5_path.find_last_of('.');
    const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    return has_ext ? h5_path.substr(0, dot) : h5_path;
}

void write_file(const std::string &path, const std::string &text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) fail(SEDEM_ERR_INVALID_ARGUMENT, "VTK file '", tmp, "': cannot create: ", std::strerror(errno));
        f << text;
        f.flush();
        if (!f) fail(SEDEM_ERR_INTERNAL, "VTK file '", tmp, "': cannot write: ", std::strerror(errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        fail(SEDEM_ERR_INTERNAL, "VTK file '", path, "': cannot rename '", tmp, "' to it: ", std::strerror(errno));
}

// Base64 of bytes (RFC 4648, with padding): the "binary" encoding of VTK XML, which keeps every
// value exactly (NaN included, which VTK's ASCII parser does not read).
void base64(std::ostream &o, const unsigned char *p, std::size_t n) {
    static const char *digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (std::size_t k = 0; k < n; k += 3) {
        const unsigned v = (unsigned(p[k]) << 16) | (k + 1 < n ? unsigned(p[k + 1]) << 8 : 0u) | (k + 2 < n ? unsigned(p[k + 2]) : 0u);
        o << digits[(v >> 18) & 63] << digits[(v >> 12) & 63] << (k + 1 < n ? digits[(v >> 6) & 63] : '=')
          << (k + 2 < n ? digits[v & 63] : '=');
    }
}

// One DataArray in VTK's binary encoding: a UInt64 byte count, then the little-endian values,
// base64-encoded together.
template <class T> void binary(std::ostream &o, const std::vector<T> &v) {
    const std::uint64_t bytes = v.size() * sizeof(T);
    std::vector<unsigned char> buf(sizeof bytes + bytes);
    std::memcpy(buf.data(), &bytes, sizeof bytes);
    if (bytes) std::memcpy(buf.data() + sizeof bytes, v.data(), bytes);
    base64(o, buf.data(), buf.size());
}

template <class T> void data_array(std::ostream &o, const char *type, const char *name, int components,
                                   std::vector<T> values, std::size_t boundary_points, T boundary_value) {
    o << "        <DataArray type=\"" << type << "\"";
    if (name) o << " Name=\"" << name << "\"";
    if (components > 1) o << " NumberOfComponents=\"" << components << "\"";
    o << " format=\"binary\">\n          ";
    values.insert(values.end(), boundary_points * static_cast<std::size_t>(components), boundary_value);
    binary(o, values);
    o << "\n        </DataArray>\n";
}

}  // namespace

std::string vtk_dir_for(const std::string &h5_path) { return stem_of(h5_path) + "_vtk"; }
std::string pvd_path_for(const std::string &h5_path) { return stem_of(h5_path) + ".pvd"; }

void write_vtu(const std::string &path, const SnapshotData &s) {
    const std::size_t n = s.id.size(), m = s.segment_body.size();
    std::ostringstream o;
    o.precision(17);
    o << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n"
      << "      <DataArray type=\"Float64\" Name=\"time_ka\" NumberOfTuples=\"1\" format=\"ascii\">" << s.time_ka
      << "</DataArray>\n"
      << "      <DataArray type=\"Float64\" Name=\"sea_level_m\" NumberOfTuples=\"1\" format=\"ascii\">"
      << s.sea_level_m << "</DataArray>\n"
      << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << n + 2 * m << "\" NumberOfCells=\"" << n + m << "\">\n";
    // Points: the disc centres, then both ends of every segment; x to the right, z up (the VTK y).
    std::vector<double> xyz;
    xyz.reserve(3 * (n + 2 * m));
    for (std::size_t i = 0; i < n; ++i) xyz.insert(xyz.end(), {s.x[i], s.z[i], 0.0});
    for (std::size_t k = 0; k < m; ++k)
        xyz.insert(xyz.end(), {s.segments[4 * k], s.segments[4 * k + 1], 0.0, s.segments[4 * k + 2], s.segments[4 * k + 3], 0.0});
    o << "      <Points>\n";
    data_array<double>(o, "Float64", nullptr, 3, xyz, 0, 0.0);
    o << "      </Points>\n      <Cells>\n";
    std::vector<std::int64_t> conn(n + 2 * m), offsets;
    for (std::size_t i = 0; i < conn.size(); ++i) conn[i] = static_cast<std::int64_t>(i);
    for (std::size_t i = 1; i <= n; ++i) offsets.push_back(static_cast<std::int64_t>(i));
    for (std::size_t k = 1; k <= m; ++k) offsets.push_back(static_cast<std::int64_t>(n + 2 * k));
    std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
    types.insert(types.end(), m, 3);         // VTK_LINE
    data_array<std::int64_t>(o, "Int64", "connectivity", 1, conn, 0, 0);
    data_array<std::int64_t>(o, "Int64", "offsets", 1, offsets, 0, 0);
    data_array<std::uint8_t>(o, "UInt8", "types", 1, types, 0, 0);
    o << "      </Cells>\n";
    // Per-disc values on the disc points; NaN (or -1) on the segment ends.
    o << "      <PointData Scalars=\"radius\">\n";
    const double nan = NAN;
    data_array<double>(o, "Float64", "radius", 1, s.radius, 2 * m, nan);
    data_array<std::uint64_t>(o, "UInt64", "id", 1, s.id, 2 * m, 0);
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.insert(v.end(), {s.vx[i], s.vz[i], 0.0});
    data_array<double>(o, "Float64", "velocity", 3, v, 2 * m, nan);
    data_array<double>(o, "Float64", "deposition_time_ka", 1, s.deposition_time_ka, 2 * m, nan);
    data_array<std::int32_t>(o, "Int32", "material", 1, s.material, 2 * m, -1);
    data_array<std::int32_t>(o, "Int32", "package", 1, s.package, 2 * m, -1);
    data_array<std::int32_t>(o, "Int32", "packet", 1, s.packet, 2 * m, -1);
    if (s.strain) data_array<double>(o, "Float64", "strain_max_shear", 1, s.strain->max_shear, 2 * m, nan);
    if (s.cumulative_strain) data_array<double>(o, "Float64", "cumulative_strain_max_shear", 1, s.cumulative_strain->max_shear, 2 * m, nan);
    if (!s.lithified.empty()) data_array<std::int32_t>(o, "Int32", "lithified", 1, s.lithified, 2 * m, -1);
    o << "      </PointData>\n      <CellData>\n";
    std::vector<std::int32_t> body(n, -1);
    body.insert(body.end(), s.segment_body.begin(), s.segment_body.end());
    data_array<std::int32_t>(o, "Int32", "segment_body", 1, body, 0, -1);
    o << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    write_file(path, o.str());
}

void write_pvd(const std::string &path, const std::vector<std::pair<double, std::string>> &entries) {
    std::ostringstream o;
    o.precision(17);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
    for (const auto &[t, file] : entries)
        o << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    o << "  </Collection>\n</VTKFile>\n";
    write_file(path, o.str());
}

}  // namespace sedem::io
