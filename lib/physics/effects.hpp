// The set of effects a simulator runs, as compile-time flags. The stepper is a template over this
// mask; every combination below is instantiated once (stepper.hpp) and one is chosen at creation,
// so the hot loop holds no branch for an effect that is off.
//
// Adding an effect: one kernel file in lib/physics, one flag here (its bit = its sedem_effect bit
// in sedem.h), one `if constexpr` call site in the stepper, and its scene key.
#pragma once
#include <cstdint>

namespace sedem {

namespace effect {
constexpr std::uint32_t rotation = 1u << 0;
constexpr std::uint32_t normal_dashpot = 1u << 1;
constexpr std::uint32_t viscous_damping = 1u << 2;
constexpr std::uint32_t body_motion = 1u << 3;
constexpr std::uint32_t energy_tracking = 1u << 4;
constexpr std::uint32_t rolling_resistance = 1u << 5;  // needs rotation
constexpr std::uint32_t bonds = 1u << 6;
constexpr std::uint32_t count = 7;
constexpr std::uint32_t all = (1u << count) - 1;
// Whether a combination can run: one that names an effect without the effect it needs cannot (the
// stepper is not compiled for it, and the simulator refuses it with the reason).
constexpr bool valid(std::uint32_t mask) { return !(mask & rolling_resistance) || (mask & rotation); }
}  // namespace effect

template <std::uint32_t Mask> struct Effects {
    static constexpr bool rotation = Mask & effect::rotation;
    static constexpr bool dashpot = Mask & effect::normal_dashpot;
    static constexpr bool viscous = Mask & effect::viscous_damping;
    static constexpr bool motion = Mask & effect::body_motion;
    static constexpr bool energy = Mask & effect::energy_tracking;
    static constexpr bool rolling = Mask & effect::rolling_resistance;
    static constexpr bool bonds = Mask & effect::bonds;
};

}  // namespace sedem
