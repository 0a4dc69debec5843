// Library version as a string, from the macros in sedem.h (one source of truth).
#pragma once
#include <string>

#include "sedem/sedem.h"

namespace sedem {

inline std::string version_string() {
    return std::to_string(SEDEM_VERSION_MAJOR) + "." + std::to_string(SEDEM_VERSION_MINOR) + "." +
           std::to_string(SEDEM_VERSION_PATCH);
}

}  // namespace sedem
