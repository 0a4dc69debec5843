// Errors inside the core carry the C API status code they map to; lib/capi turns them into a
// status and the handle's last-error message. Thrown before anything is changed.
#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

#include "sedem/sedem.h"

namespace sedem {

struct Error : std::runtime_error {
    sedem_status status;
    Error(sedem_status s, const std::string &msg) : std::runtime_error(msg), status(s) {}
};

template <class... A> [[noreturn]] void fail(sedem_status s, const A &...parts) {
    std::ostringstream os;
    os.precision(10);
    (os << ... << parts);
    throw Error(s, os.str());
}

}  // namespace sedem
