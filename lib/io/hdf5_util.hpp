// HDF5 plumbing shared by the run files and the checkpoint files (lib/io only): HDF5's own error
// printing silenced while we work and its innermost message put in ours, every handle closed
// through RAII, and typed readers and writers of attributes and datasets.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace sedem::io::h5 {

// ---------------------------------------------------------------------------------------------
// HDF5 plumbing: silence the library's own error printing while we work, collect its innermost
// message for ours, and close every handle through RAII.

class QuietHdf5 {
public:
    QuietHdf5() {
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        H5Eclear2(H5E_DEFAULT);
    }
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
    QuietHdf5(const QuietHdf5 &) = delete;
    QuietHdf5 &operator=(const QuietHdf5 &) = delete;

private:
    H5E_auto2_t func_ = nullptr;
    void *data_ = nullptr;
};

inline herr_t collect_innermost(unsigned n, const H5E_error2_t *err, void *out) {
    if (n == 0 && err->desc) *static_cast<std::string *>(out) = err->desc;
    return 0;
}

// The innermost message of HDF5's error stack (e.g. "unable to open file: name = ...,
// errno = 13, error message = 'Permission denied'"), or "" if the stack is empty.
inline std::string hdf5_detail() {
    std::string msg;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_innermost, &msg);
    H5Eclear2(H5E_DEFAULT);
    return msg.empty() ? msg : " (HDF5: " + msg + ")";
}

[[noreturn]] inline void fail_h5(sedem_status status, const char *kind, const std::string &file, const std::string &what) {
    const std::string detail = hdf5_detail();
    fail(status, kind, " '", file, "': ", what, detail);
}

class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(Handle &&o) noexcept : id_(std::exchange(o.id_, -1)), closer_(o.closer_) {}
    Handle &operator=(Handle &&o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, -1);
            closer_ = o.closer_;
        }
        return *this;
    }
    Handle(const Handle &) = delete;
    Handle &operator=(const Handle &) = delete;
    ~Handle() { reset(); }
    hid_t get() const { return id_; }
    hid_t release() { return std::exchange(id_, -1); }
    void reset() {
        if (id_ >= 0 && closer_) closer_(id_);
        id_ = -1;
    }

private:
    hid_t id_ = -1;
    Closer closer_ = nullptr;
};

// Context for one file: names it in every error.
struct Ctx {
    const std::string &file;
    sedem_status status;  // what a failed HDF5 call maps to
    const char *kind = "HDF5 run file";  // how messages name the file

    Handle own(hid_t id, Handle::Closer closer, const std::string &what) const {
        if (id < 0) fail_h5(status, kind, file, what);
        return Handle(id, closer);
    }
    void check(herr_t rc, const std::string &what) const {
        if (rc < 0) fail_h5(status, kind, file, what);
    }
};

inline Handle string_type(const Ctx &c) {
    Handle t = c.own(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
    c.check(H5Tset_size(t.get(), H5T_VARIABLE), "cannot make a variable-length string type");
    c.check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "cannot set UTF-8 on a string type");
    return t;
}

// --- writing ---------------------------------------------------------------------------------

inline void write_string_attr(const Ctx &c, hid_t loc, const char *name, const std::string &value) {
    Handle type = string_type(c);
    Handle space = c.own(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a scalar dataspace");
    Handle attr = c.own(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        H5Aclose, std::string("cannot create attribute '") + name + "'");
    const char *p = value.c_str();
    c.check(H5Awrite(attr.get(), type.get(), &p), std::string("cannot write attribute '") + name + "'");
}

template <class T>
inline void write_scalar_attr(const Ctx &c, hid_t loc, const char *name, hid_t file_type, hid_t mem_type,
                       T value) {
    Handle space = c.own(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a scalar dataspace");
    Handle attr = c.own(H5Acreate2(loc, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        H5Aclose, std::string("cannot create attribute '") + name + "'");
    c.check(H5Awrite(attr.get(), mem_type, &value), std::string("cannot write attribute '") + name + "'");
}

inline void write_double_attr(const Ctx &c, hid_t loc, const char *name, double v) {
    write_scalar_attr(c, loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v);
}
inline void write_u64_attr(const Ctx &c, hid_t loc, const char *name, std::uint64_t v) {
    write_scalar_attr(c, loc, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, v);
}
inline void write_i32_attr(const Ctx &c, hid_t loc, const char *name, std::int32_t v) {
    write_scalar_attr(c, loc, name, H5T_STD_I32LE, H5T_NATIVE_INT32, v);
}
inline void write_i64_attr(const Ctx &c, hid_t loc, const char *name, std::int64_t v) {
    write_scalar_attr(c, loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, v);
}

template <class T> struct H5Types;
template <> struct H5Types<double> {
    static hid_t file() { return H5T_IEEE_F64LE; }
    static hid_t mem() { return H5T_NATIVE_DOUBLE; }
};
template <> struct H5Types<std::int32_t> {
    static hid_t file() { return H5T_STD_I32LE; }
    static hid_t mem() { return H5T_NATIVE_INT32; }
};
template <> struct H5Types<std::int64_t> {
    static hid_t file() { return H5T_STD_I64LE; }
    static hid_t mem() { return H5T_NATIVE_INT64; }
};
template <> struct H5Types<std::uint64_t> {
    static hid_t file() { return H5T_STD_U64LE; }
    static hid_t mem() { return H5T_NATIVE_UINT64; }
};
template <> struct H5Types<std::uint32_t> {
    static hid_t file() { return H5T_STD_U32LE; }
    static hid_t mem() { return H5T_NATIVE_UINT32; }
};
template <> struct H5Types<std::uint8_t> {
    static hid_t file() { return H5T_STD_U8LE; }
    static hid_t mem() { return H5T_NATIVE_UINT8; }
};
template <> struct H5Types<std::int8_t> {
    static hid_t file() { return H5T_STD_I8LE; }
    static hid_t mem() { return H5T_NATIVE_INT8; }
};

// A 1-D (cols == 0) or n x cols dataset of numbers, with its `units` attribute.
template <class T>
inline void write_array(const Ctx &c, hid_t loc, const char *name, const std::vector<T> &v,
                 const char *units, hsize_t cols = 0) {
    const int rank = cols == 0 ? 1 : 2;
    hsize_t dims[2] = {cols == 0 ? hsize_t(v.size()) : hsize_t(v.size()) / cols, cols};
    Handle space = c.own(H5Screate_simple(rank, dims, nullptr), H5Sclose, "cannot create a dataspace");
    Handle ds = c.own(H5Dcreate2(loc, name, H5Types<T>::file(), space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT),
                      H5Dclose, std::string("cannot create dataset '") + name + "'");
    if (!v.empty())
        c.check(H5Dwrite(ds.get(), H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                std::string("cannot write dataset '") + name + "'");
    write_string_attr(c, ds.get(), "units", units);
}

// A 1-D dataset of variable-length UTF-8 strings (rank 0 = scalar dataset of one string).
inline void write_strings(const Ctx &c, hid_t loc, const char *name, const std::vector<std::string> &v,
                   bool scalar) {
    Handle type = string_type(c);
    hsize_t n = v.size();
    Handle space = scalar ? c.own(H5Screate(H5S_SCALAR), H5Sclose, "cannot create a dataspace")
                          : c.own(H5Screate_simple(1, &n, nullptr), H5Sclose, "cannot create a dataspace");
    Handle ds = c.own(H5Dcreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Dclose, std::string("cannot create dataset '") + name + "'");
    std::vector<const char *> ptrs;
    for (const auto &s : v) ptrs.push_back(s.c_str());
    if (!ptrs.empty())
        c.check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()),
                std::string("cannot write dataset '") + name + "'");
    write_string_attr(c, ds.get(), "units", "1");
}

// File access for writer and readers alike (HDF5 refuses to open a file twice in one process
// with different locking flags): no file lock, so a plotting script can read a run that is still
// writing (each snapshot is flushed before the next begins).
inline Handle file_access(const Ctx &c) {
    Handle fapl = c.own(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create file access properties");
#if H5_VERSION_GE(1, 10, 7)
    c.check(H5Pset_file_locking(fapl.get(), 0, 1), "cannot disable file locking");
#endif
    return fapl;
}

inline Handle create_group(const Ctx &c, hid_t loc, const char *name) {
    return c.own(H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                 std::string("cannot create group '") + name + "'");
}

// --- reading ---------------------------------------------------------------------------------

inline bool exists(hid_t loc, const char *name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

inline std::string read_string_attr(const Ctx &c, hid_t loc, const char *name) {
    Handle attr = c.own(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose,
                        std::string("missing attribute '") + name + "'");
    Handle ftype = c.own(H5Aget_type(attr.get()), H5Tclose, "cannot get an attribute type");
    if (H5Tget_class(ftype.get()) != H5T_STRING)
        fail(SEDEM_ERR_INVALID_ARGUMENT, c.kind, " '", c.file, "': attribute '", name,
             "' is not a string");
    if (H5Tis_variable_str(ftype.get()) > 0) {
        Handle type = string_type(c);
        char *p = nullptr;
        c.check(H5Aread(attr.get(), type.get(), &p), std::string("cannot read attribute '") + name + "'");
        std::string s = p ? p : "";
        H5free_memory(p);
        return s;
    }
    const std::size_t size = H5Tget_size(ftype.get());
    std::string s(size, '\0');
    Handle type = c.own(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
    c.check(H5Tset_size(type.get(), size), "cannot size a string type");
    c.check(H5Aread(attr.get(), type.get(), s.data()), std::string("cannot read attribute '") + name + "'");
    s.resize(std::strlen(s.c_str()));
    return s;
}

template <class T> inline T read_scalar_attr(const Ctx &c, hid_t loc, const char *name) {
    Handle attr = c.own(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose,
                        std::string("missing attribute '") + name + "'");
    T v{};
    c.check(H5Aread(attr.get(), H5Types<T>::mem(), &v), std::string("cannot read attribute '") + name + "'");
    return v;
}

// Reads a numeric dataset of rank 1 (cols == 0) or n x cols, converting to T.
template <class T>
inline std::vector<T> read_array(const Ctx &c, hid_t loc, const std::string &where, const char *name,
                          hsize_t cols = 0) {
    Handle ds = c.own(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose,
                      "missing dataset '" + where + "/" + name + "'");
    Handle space = c.own(H5Dget_space(ds.get()), H5Sclose, "cannot get a dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    if (rank != (cols == 0 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
        (cols != 0 && dims[1] != cols))
        fail(SEDEM_ERR_INVALID_ARGUMENT, c.kind, " '", c.file, "': dataset '", where, "/",
             name, "' has the wrong shape (expected ", cols == 0 ? std::string("n") : "n x " + std::to_string(cols), ")");
    std::vector<T> v(cols == 0 ? dims[0] : dims[0] * cols);
    if (!v.empty())
        c.check(H5Dread(ds.get(), H5Types<T>::mem(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()),
                "cannot read dataset '" + where + "/" + name + "'");
    return v;
}

inline std::vector<std::string> read_strings(const Ctx &c, hid_t loc, const std::string &where,
                                      const char *name) {
    Handle ds = c.own(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose,
                      "missing dataset '" + where + "/" + name + "'");
    Handle space = c.own(H5Dget_space(ds.get()), H5Sclose, "cannot get a dataspace");
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    Handle ftype = c.own(H5Dget_type(ds.get()), H5Tclose, "cannot get a dataset type");
    if (H5Tget_class(ftype.get()) != H5T_STRING)
        fail(SEDEM_ERR_INVALID_ARGUMENT, c.kind, " '", c.file, "': dataset '", where, "/",
             name, "' does not hold strings");
    std::vector<std::string> out;
    if (n <= 0) return out;
    if (H5Tis_variable_str(ftype.get()) > 0) {
        Handle type = string_type(c);
        std::vector<char *> ptrs(std::size_t(n), nullptr);
        c.check(H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()),
                "cannot read dataset '" + where + "/" + name + "'");
        for (char *p : ptrs) out.emplace_back(p ? p : "");
        H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, ptrs.data());
    } else {
        const std::size_t size = H5Tget_size(ftype.get());
        std::vector<char> buf(size * std::size_t(n));
        Handle type = c.own(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create a string type");
        c.check(H5Tset_size(type.get(), size), "cannot size a string type");
        c.check(H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()),
                "cannot read dataset '" + where + "/" + name + "'");
        for (hssize_t i = 0; i < n; ++i) {
            const char *p = buf.data() + std::size_t(i) * size;
            out.emplace_back(p, strnlen(p, size));
        }
    }
    return out;
}

}  // namespace sedem::io::h5
