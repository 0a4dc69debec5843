// A named store of arrays that saves or restores the whole state of a simulator or a delta run
// (checkpoint and restart). One function per class walks its state through an archive, the same
// walk saving and loading, so a member cannot be saved and forgotten on load. The core knows only
// this interface; lib/io/state_file.hpp keeps it in an HDF5 file.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace sedem {

class StateArchive {
public:
    virtual ~StateArchive() = default;
    virtual bool loading() const = 0;
    // Saving stores v under name ("group/sub/name"); loading replaces v with the stored array (any
    // length). A missing or mistyped name on load is an error naming it.
    virtual void array(const std::string &name, std::vector<double> &v) = 0;
    virtual void array(const std::string &name, std::vector<std::uint64_t> &v) = 0;
    virtual void array(const std::string &name, std::vector<std::int64_t> &v) = 0;
    virtual void array(const std::string &name, std::vector<std::uint32_t> &v) = 0;
    virtual void array(const std::string &name, std::vector<std::int32_t> &v) = 0;
    virtual void array(const std::string &name, std::vector<std::uint8_t> &v) = 0;
    virtual void array(const std::string &name, std::vector<std::int8_t> &v) = 0;
    // Text as its bytes.
    virtual void text(const std::string &name, std::string &s) = 0;

    // One number (stored as a one-element array of its width: bool as uint8, other integers as
    // int64 or uint64).
    template <class T> void value(const std::string &name, T &x) {
        using S = std::conditional_t<std::is_same_v<T, bool>, std::uint8_t,
                  std::conditional_t<std::is_floating_point_v<T>, double,
                  std::conditional_t<std::is_signed_v<T>, std::int64_t, std::uint64_t>>>;
        std::vector<S> v;
        if (!loading()) v.push_back(static_cast<S>(x));
        array(name, v);
        if (loading()) {
            if (v.size() != 1) fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: '", name, "' holds ", v.size(), " values, expected 1");
            x = static_cast<T>(v[0]);
        }
    }

    // A vector of records as one array per field: field(e) returns a reference to the field of
    // record e (a number, or a std::array of numbers stored as consecutive values). Loading
    // resizes v to the stored count first (count() below).
    template <class R, class F> void column(const std::string &name, std::vector<R> &v, F &&field) {
        using Field = std::remove_reference_t<decltype(field(std::declval<R &>()))>;
        if constexpr (is_std_array<Field>::value) {
            using E = typename Field::value_type;
            constexpr std::size_t w = std::tuple_size_v<Field>;
            std::vector<E> col;
            if (!loading())
                for (R &e : v) col.insert(col.end(), field(e).begin(), field(e).end());
            array(name, col);
            if (loading()) {
                check_count(name, col.size(), v.size() * w);
                for (std::size_t k = 0; k < v.size(); ++k)
                    for (std::size_t c = 0; c < w; ++c) field(v[k])[c] = col[k * w + c];
            }
        } else {
            using E = std::conditional_t<std::is_same_v<Field, bool>, std::uint8_t, Field>;
            std::vector<E> col;
            if (!loading())
                for (R &e : v) col.push_back(static_cast<E>(field(e)));
            array(name, col);
            if (loading()) {
                check_count(name, col.size(), v.size());
                for (std::size_t k = 0; k < v.size(); ++k) field(v[k]) = static_cast<Field>(col[k]);
            }
        }
    }
    // The record count of a columned vector: saved, or read and v resized to it.
    template <class R> void count(const std::string &name, std::vector<R> &v) {
        std::uint64_t n = v.size();
        value(name, n);
        if (loading()) v.resize(n);
    }

private:
    template <class T> struct is_std_array : std::false_type {};
    template <class T, std::size_t N> struct is_std_array<std::array<T, N>> : std::true_type {};
    static void check_count(const std::string &name, std::size_t got, std::size_t want) {
        if (got != want) fail(SEDEM_ERR_INVALID_ARGUMENT, "checkpoint: '", name, "' holds ", got, " values, expected ", want);
    }
};

}  // namespace sedem
