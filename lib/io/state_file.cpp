// Checkpoint files in HDF5 (C API). Layout: docs/output-format.md, "Checkpoint files".
#include "io/state_file.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/version.hpp"
#include "io/hdf5_util.hpp"

namespace sedem::io {
namespace {
using namespace h5;

constexpr const char *kFormatName = "sedem-checkpoint";
constexpr const char *kKind = "checkpoint";
constexpr hsize_t kChunk = hsize_t(1) << 16;  // values per chunk (each chunk has its own checksum)

class Writer final : public StateArchive {
public:
    Writer(const Ctx &c, hid_t root) : c_(c), root_(root) {
        lcpl_ = c.own(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "cannot create link properties");
        c.check(H5Pset_create_intermediate_group(lcpl_.get(), 1), "cannot set intermediate groups");
    }
    bool loading() const override { return false; }
    void array(const std::string &n, std::vector<double> &v) override { put(n, v); }
    void array(const std::string &n, std::vector<std::uint64_t> &v) override { put(n, v); }
    void array(const std::string &n, std::vector<std::int64_t> &v) override { put(n, v); }
    void array(const std::string &n, std::vector<std::uint32_t> &v) override { put(n, v); }
    void array(const std::string &n, std::vector<std::int32_t> &v) override { put(n, v); }
    void array(const std::string &n, std::vector<std::uint8_t> &v) override { put(n, v); }
    void array(const std::string &n, std::vector<std::int8_t> &v) override { put(n, v); }
    void text(const std::string &n, std::string &s) override {
        Handle type = string_type(c_);
        Handle space = c_.own(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a dataspace");
        Handle ds = c_.own(H5Dcreate2(root_, n.c_str(), type.get(), space.get(), lcpl_.get(), H5P_DEFAULT, H5P_DEFAULT),
                           H5Dclose, "cannot create dataset '" + n + "'");
        const char *p = s.c_str();
        c_.check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "cannot write dataset '" + n + "'");
    }

private:
    template <class T> void put(const std::string &n, const std::vector<T> &v) {
        hsize_t dims = v.size();
        Handle space = c_.own(H5Screate_simple(1, &dims, nullptr), H5Sclose, "cannot create a dataspace");
        Handle dcpl = c_.own(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot create dataset properties");
        if (dims > 0) {
            const hsize_t chunk = dims < kChunk ? dims : kChunk;
            c_.check(H5Pset_chunk(dcpl.get(), 1, &chunk), "cannot chunk dataset '" + n + "'");
            c_.check(H5Pset_fletcher32(dcpl.get()), "cannot checksum dataset '" + n + "'");
        }
        Handle ds = c_.own(H5Dcreate2(root_, n.c_str(), H5Types<T>::file(), space.get(), lcpl_.get(), dcpl.get(), H5P_DEFAULT),
                           H5Dclose, "cannot create dataset '" + n + "'");
        if (!v.empty())
            c_.check(H5Dwrite(ds.get(), H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                     "cannot write dataset '" + n + "'");
    }
    const Ctx &c_;
    hid_t root_;
    Handle lcpl_;
};

class Reader final : public StateArchive {
public:
    Reader(const Ctx &c, hid_t root) : c_(c), root_(root) {}
    bool loading() const override { return true; }
    void array(const std::string &n, std::vector<double> &v) override { get(n, v); }
    void array(const std::string &n, std::vector<std::uint64_t> &v) override { get(n, v); }
    void array(const std::string &n, std::vector<std::int64_t> &v) override { get(n, v); }
    void array(const std::string &n, std::vector<std::uint32_t> &v) override { get(n, v); }
    void array(const std::string &n, std::vector<std::int32_t> &v) override { get(n, v); }
    void array(const std::string &n, std::vector<std::uint8_t> &v) override { get(n, v); }
    void array(const std::string &n, std::vector<std::int8_t> &v) override { get(n, v); }
    void text(const std::string &n, std::string &s) override {
        const std::vector<std::string> v = read_strings(c_, root_, "/state", n.c_str());
        if (v.size() != 1) fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c_.file, "': dataset '/state/", n, "' is not one string");
        s = v[0];
    }

private:
    template <class T> void get(const std::string &n, std::vector<T> &v) {
        if (H5Lexists(root_, n.c_str(), H5P_DEFAULT) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c_.file, "': missing dataset '/state/", n, "'");
        }
        Handle ds = c_.own(H5Dopen2(root_, n.c_str(), H5P_DEFAULT), H5Dclose, "cannot open dataset '/state/" + n + "'");
        Handle type = c_.own(H5Dget_type(ds.get()), H5Tclose, "cannot get a dataset type");
        if (H5Tequal(type.get(), H5Types<T>::file()) <= 0)
            fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c_.file, "': dataset '/state/", n, "' has the wrong type");
        v = read_array<T>(c_, root_, "/state", n.c_str());
    }
    const Ctx &c_;
    hid_t root_;
};

Handle open_checked(const Ctx &c, CheckpointHeader &h) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(c.file, ec))
        fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c.file, "': ",
             std::filesystem::exists(c.file, ec) ? "not a regular file" : "no such file");
#if H5_VERSION_GE(1, 12, 0)
    const htri_t is_hdf5 = H5Fis_accessible(c.file.c_str(), H5P_DEFAULT);
#else
    const htri_t is_hdf5 = H5Fis_hdf5(c.file.c_str());
#endif
    if (is_hdf5 <= 0) {
        H5Eclear2(H5E_DEFAULT);
        fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c.file, "': not an HDF5 file, or a truncated or damaged one");
    }
    Handle fapl = file_access(c);
    Handle f = c.own(H5Fopen(c.file.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose, "cannot open (truncated or damaged?)");
    if (H5Aexists(f.get(), "format") <= 0 || read_string_attr(c, f.get(), "format") != kFormatName) {
        H5Eclear2(H5E_DEFAULT);
        fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c.file, "': not a sedem checkpoint (no root attribute format = '",
             kFormatName, "')");
    }
    h.version = static_cast<int>(read_scalar_attr<std::int64_t>(c, f.get(), "checkpoint_version"));
    if (h.version != kCheckpointVersion)
        fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", c.file, "': checkpoint_version ", h.version,
             "; this library (", version_string(), ") reads version ", kCheckpointVersion);
    h.kind = read_string_attr(c, f.get(), "kind");
    h.library_version = read_string_attr(c, f.get(), "library_version");
    return f;
}

}  // namespace

void write_checkpoint(const std::string &path, const std::string &kind, const std::function<void(StateArchive &)> &save) {
    if (path.empty()) fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: empty path");
    const std::string tmp = path + ".tmp";
    QuietHdf5 quiet;
    Ctx c{tmp, SEDEM_ERR_INVALID_ARGUMENT, kKind};
    try {
        {
            Handle fapl = file_access(c);
            Handle f = c.own(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, "cannot create");
            write_string_attr(c, f.get(), "format", kFormatName);
            write_i64_attr(c, f.get(), "checkpoint_version", kCheckpointVersion);
            write_string_attr(c, f.get(), "kind", kind);
            write_string_attr(c, f.get(), "library_version", version_string());
            {
                Handle g = create_group(c, f.get(), "state");
                Writer w(c, g.get());
                save(w);
            }
            c.check(H5Fflush(f.get(), H5F_SCOPE_GLOBAL), "cannot flush");
            if (H5Fclose(f.release()) < 0) fail_h5(SEDEM_ERR_INVALID_ARGUMENT, kKind, tmp, "cannot close");
        }
        std::error_code ec;
        std::filesystem::rename(tmp, path, ec);
        if (ec) fail(SEDEM_ERR_INVALID_ARGUMENT, kKind, " '", path, "': cannot replace it with '", tmp, "': ", ec.message());
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
}

CheckpointHeader read_checkpoint_header(const std::string &path) {
    QuietHdf5 quiet;
    Ctx c{path, SEDEM_ERR_INVALID_ARGUMENT, kKind};
    CheckpointHeader h;
    open_checked(c, h);
    return h;
}

void read_checkpoint(const std::string &path, const std::function<void(StateArchive &, const CheckpointHeader &)> &load) {
    QuietHdf5 quiet;
    Ctx c{path, SEDEM_ERR_INVALID_ARGUMENT, kKind};
    CheckpointHeader h;
    Handle f = open_checked(c, h);
    Handle g = c.own(H5Gopen2(f.get(), "state", H5P_DEFAULT), H5Gclose, "missing group '/state'");
    Reader r(c, g.get());
    load(r, h);
}

void save_simulation(const Simulation &sim, const std::string &path) {
    write_checkpoint(path, "simulation", [&](StateArchive &a) { sim.save_state(a); });
}

std::unique_ptr<Simulation> load_simulation(const std::string &path, int threads) {
    std::unique_ptr<Simulation> sim;
    read_checkpoint(path, [&](StateArchive &a, const CheckpointHeader &h) {
        if (h.kind != "simulation")
            fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint '", path, "' holds a ", h.kind, ", not a simulator");
        sim = Simulation::load_state(a, threads);
    });
    return sim;
}

}  // namespace sedem::io
