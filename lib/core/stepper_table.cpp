// The table of stepping loops by effect combination. Each combination's loop is compiled in a unit
// of its own (stepper.hpp, stepper_effects.cpp.in); this unit only takes their addresses.
#include <array>
#include <utility>

#include "core/simulation.hpp"

namespace sedem {

#ifdef SEDEM_COMPILED_EFFECTS
constexpr std::uint32_t compiled_effects = SEDEM_COMPILED_EFFECTS & effect::all;
#else
constexpr std::uint32_t compiled_effects = effect::all;
#endif

namespace {
// A combination outside the compiled effects, or one that cannot run (effect::valid), has no
// loop (nullptr; the constructor refuses it).
template <std::uint32_t M> constexpr bool compiled() { return (M & ~compiled_effects) == 0 && effect::valid(M); }
template <std::uint32_t M> constexpr Simulation::StepFn step_entry() {
    if constexpr (compiled<M>()) return &Simulation::step_with<M>;
    else return nullptr;
}
template <std::uint32_t M> constexpr Simulation::ForceFn force_entry() {
    if constexpr (compiled<M>()) return &Simulation::forces_with<M>;
    else return nullptr;
}
template <std::uint32_t M> constexpr Simulation::EnergyFn energy_entry() {
    if constexpr (effect::valid(M)) return &ContactLaw<Effects<M>>::elastic_energy;
    else return nullptr;
}
template <std::size_t... M>
constexpr std::array<Simulation::EnergyFn, sizeof...(M)> make_energy_table(std::index_sequence<M...>) {
    return {energy_entry<static_cast<std::uint32_t>(M)>()...};
}
template <std::size_t... M>
constexpr std::array<Simulation::StepFn, sizeof...(M)> make_step_table(std::index_sequence<M...>) {
    return {step_entry<static_cast<std::uint32_t>(M)>()...};
}
template <std::size_t... M>
constexpr std::array<Simulation::ForceFn, sizeof...(M)> make_force_table(std::index_sequence<M...>) {
    return {force_entry<static_cast<std::uint32_t>(M)>()...};
}
}  // namespace

std::uint32_t Simulation::compiled_effects() { return sedem::compiled_effects; }

// Every combination of the effects in physics/effects.hpp (that this build compiles).
const std::array<Simulation::StepFn, 1u << effect::count> Simulation::step_table_ =
    make_step_table(std::make_index_sequence<1u << effect::count>{});
const std::array<Simulation::ForceFn, 1u << effect::count> Simulation::force_table_ =
    make_force_table(std::make_index_sequence<1u << effect::count>{});
// Every valid combination's contact law, its loop compiled or not (the diagnostics' elastic energy).
const std::array<Simulation::EnergyFn, 1u << effect::count> Simulation::elastic_energy_table_ =
    make_energy_table(std::make_index_sequence<1u << effect::count>{});

}  // namespace sedem
