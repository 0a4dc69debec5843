// Particle store: structure of arrays, one row per disc, rows in cache order (sorted by cell at
// each neighbour-list rebuild). Rotation arrays exist only when the rotation effect is on.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sedem {

struct ParticleStore {
    // Translational state, always present.
    std::vector<double> x, y;        // centre (m)
    std::vector<double> vx, vy;      // velocity (m/s)
    std::vector<double> fx, fy;      // total force of the last evaluation (N/m)
    std::vector<double> radius;      // m
    std::vector<double> inv_mass;    // 1/(kg/m)
    std::vector<double> mass;        // kg/m
    std::vector<double> created;     // model time of addition (s)
    std::vector<std::uint64_t> id;
    std::vector<std::int32_t> material;
    // Position at the last neighbour-list build, for the displacement criterion.
    std::vector<double> x_built, y_built;

    // Rotation effect only.
    bool rotation = false;
    std::vector<double> angle, omega, torque, inv_inertia;

    // Energy-tracking effect only: work dissipated by each disc's own viscous damping and its share
    // of contact dissipation (J/m). Kept per disc so the total is summed in a fixed order.
    bool energy = false;
    std::vector<double> dissipated;

    std::size_t size() const { return x.size(); }

    void enable(bool with_rotation, bool with_energy) { rotation = with_rotation; energy = with_energy; }

    // Append one disc; all optional arrays follow the effects.
    void push(double px, double py, double pvx, double pvy, double r, double m, double t,
              std::uint64_t pid, std::int32_t mat) {
        x.push_back(px); y.push_back(py); vx.push_back(pvx); vy.push_back(pvy);
        fx.push_back(0.0); fy.push_back(0.0); radius.push_back(r);
        mass.push_back(m); inv_mass.push_back(1.0 / m); created.push_back(t);
        id.push_back(pid); material.push_back(mat);
        x_built.push_back(px); y_built.push_back(py);
        if (rotation) {
            angle.push_back(0.0); omega.push_back(0.0); torque.push_back(0.0);
            inv_inertia.push_back(2.0 / (m * r * r));  // disc: I = m r^2 / 2
        }
        if (energy) dissipated.push_back(0.0);
    }

    // Keep rows whose keep[i] != 0, in order; returns the number removed.
    template <class Keep> std::size_t compact(const Keep &keep) {
        std::size_t n = size(), w = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!keep[i]) continue;
            if (w != i) move_row(i, w);
            ++w;
        }
        resize(w);
        return n - w;
    }

    // Reorder rows so that new row k is old row order[k], the arrays shared out among `team`
    // threads (each array is permuted whole by one of them).
    void permute(const std::vector<std::uint32_t> &order, int team = 1) {
        std::vector<double> *d[17] = {&x, &y, &vx, &vy, &fx, &fy, &radius, &mass, &inv_mass, &created, &x_built, &y_built};
        int nd = 12;
        if (rotation) { d[nd++] = &angle; d[nd++] = &omega; d[nd++] = &torque; d[nd++] = &inv_inertia; }
        if (energy) d[nd++] = &dissipated;
#pragma omp parallel for num_threads(team) schedule(dynamic, 1)
        for (int k = 0; k < nd + 2; ++k) {
            if (k < nd) permute_one(*d[k], order);
            else if (k == nd) permute_one(id, order);
            else permute_one(material, order);
        }
    }

    std::size_t memory_bytes() const {
        std::size_t b = 0;
        auto add = [&b](const auto &v) { b += v.capacity() * sizeof(v[0]); };
        add(x); add(y); add(vx); add(vy); add(fx); add(fy); add(radius); add(inv_mass); add(mass);
        add(created); add(id); add(material); add(x_built); add(y_built);
        add(angle); add(omega); add(torque); add(inv_inertia); add(dissipated);
        return b;
    }

private:
    template <class T> static void permute_one(std::vector<T> &v, const std::vector<std::uint32_t> &order) {
        std::vector<T> out(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
        v.swap(out);
    }
    void move_row(std::size_t from, std::size_t to) {
        x[to] = x[from]; y[to] = y[from]; vx[to] = vx[from]; vy[to] = vy[from];
        fx[to] = fx[from]; fy[to] = fy[from]; radius[to] = radius[from];
        mass[to] = mass[from]; inv_mass[to] = inv_mass[from]; created[to] = created[from];
        id[to] = id[from]; material[to] = material[from];
        x_built[to] = x_built[from]; y_built[to] = y_built[from];
        if (rotation) {
            angle[to] = angle[from]; omega[to] = omega[from]; torque[to] = torque[from];
            inv_inertia[to] = inv_inertia[from];
        }
        if (energy) dissipated[to] = dissipated[from];
    }
    void resize(std::size_t n) {
        x.resize(n); y.resize(n); vx.resize(n); vy.resize(n); fx.resize(n); fy.resize(n);
        radius.resize(n); mass.resize(n); inv_mass.resize(n); created.resize(n); id.resize(n);
        material.resize(n); x_built.resize(n); y_built.resize(n);
        if (rotation) { angle.resize(n); omega.resize(n); torque.resize(n); inv_inertia.resize(n); }
        if (energy) dissipated.resize(n);
    }
};

}  // namespace sedem
