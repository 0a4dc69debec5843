// Disc rotation: moment of inertia m r^2 / 2; a tangential contact force F_t at lever arm a makes
// a torque a F_t. Lever arms run from each centre to the contact point (a_i + a_j = centre
// distance), which keeps the pair's total angular momentum balanced exactly.
#pragma once

namespace sedem::rotation {

// Lever arms of discs i and j for a disc-disc contact with centre distance d and overlap delta.
inline void lever_arms(double ri, double rj, double delta, double &ai, double &aj) {
    ai = ri - 0.5 * delta;
    aj = rj - 0.5 * delta;
}

}  // namespace sedem::rotation
